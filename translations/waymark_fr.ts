<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>CodeSheet</name>
    <message>
        <location filename="../widgets/code_sheet.cpp" line="241"/>
        <source>Waymark codes — page %1/%2 — side %3 cm</source>
        <translation>Codes Waymark — page %1/%2 — côté %3 cm</translation>
    </message>
    <message>
        <location filename="../widgets/code_sheet.cpp" line="321"/>
        <source>cannot paint on the output device</source>
        <translation>impossible de dessiner sur le périphérique de sortie</translation>
    </message>
    <message>
        <location filename="../widgets/code_sheet.cpp" line="334"/>
        <source>the output device refused a new page</source>
        <translation>le périphérique de sortie a refusé une nouvelle page</translation>
    </message>
</context>
<context>
    <name>MissionStates</name>
    <message>
        <location filename="../app/studio/state_names.cpp" line="28"/>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="30"/>
        <source>done</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="32"/>
        <source>aborted</source>
        <translation>annulée</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="34"/>
        <source>failed</source>
        <translation>échouée</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/studio/main_window.cpp" line="62"/>
        <source>Waymark projects (*.waymark);;All files (*)</source>
        <translation>Projets Waymark (*.waymark);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../widgets/map_scenes.cpp" line="263"/>
        <source>%1 m without a mapped light (limit %2 m)</source>
        <translation>%1 m sans lampe cartographiée (limite %2 m)</translation>
    </message>
    <message>
        <location filename="../widgets/map_scenes.cpp" line="366"/>
        <source>The local view&apos;s window in the robot map</source>
        <translation>La fenêtre de la vue locale dans la carte du robot</translation>
    </message>
</context>
<context>
    <name>RobotStates</name>
    <message>
        <location filename="../app/studio/state_names.cpp" line="11"/>
        <source>idle</source>
        <translation>à l&apos;arrêt</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="13"/>
        <source>learning</source>
        <translation>apprentissage</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="15"/>
        <source>navigating</source>
        <translation>en navigation</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="17"/>
        <source>paused</source>
        <translation>en pause</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="19"/>
        <source>stopped</source>
        <translation>arrêté</translation>
    </message>
</context>
<context>
    <name>TopoMapView</name>
    <message>
        <location filename="../widgets/topo_map_items.cpp" line="178"/>
        <source>Unexplored corridor</source>
        <translation>Couloir inexploré</translation>
    </message>
</context>
<context>
    <name>UndoCommands</name>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="43"/>
        <source>Add waypoint</source>
        <translation>Ajouter un point de passage</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="51"/>
        <source>Move waypoint %1</source>
        <translation>Déplacer le point de passage %1</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="67"/>
        <source>Delete waypoint %1</source>
        <translation>Supprimer le point de passage %1</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="74"/>
        <source>Reorder waypoints</source>
        <translation>Réordonner les points de passage</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="83"/>
        <source>Rename route</source>
        <translation>Renommer l’itinéraire</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="89"/>
        <source>Add route</source>
        <translation>Ajouter un itinéraire</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="96"/>
        <source>Add robot %1</source>
        <translation>Ajouter le robot %1</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="103"/>
        <source>Remove robot %1</source>
        <translation>Retirer le robot %1</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="110"/>
        <source>Delete route</source>
        <translation>Supprimer l’itinéraire</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="130"/>
        <source>Use learned map</source>
        <translation>Utiliser la carte apprise</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="148"/>
        <source>Set marker map</source>
        <translation>Définir la carte des codes</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="167"/>
        <source>Rename node %1</source>
        <translation>Renommer le nœud %1</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="136"/>
        <source>Route 1</source>
        <translation>Itinéraire 1</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="156"/>
        <source>Set topological map</source>
        <translation>Définir la carte topologique</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="57"/>
        <source>Waymark studio: map editor and mission console for landmark robots.</source>
        <translation>Waymark studio : éditeur de cartes et console de mission pour robots à amers.</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="63"/>
        <source>Start a simulated robot, learn its map and connect.</source>
        <translation>Démarrer un robot simulé, apprendre sa carte et se connecter.</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="66"/>
        <source>Simulation speed-up for --demo (default 10).</source>
        <translation>Accélération de la simulation pour --demo (10 par défaut).</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="70"/>
        <source>User interface language (fr, ja, en).</source>
        <translation>Langue de l’interface (fr, ja, en).</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="78"/>
        <source>A topological map (waymark-topo-map JSON) to show.</source>
        <translation>Une carte topologique (JSON waymark-topo-map) à afficher.</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="82"/>
        <source>Run --demo on this scenario (a file, or a sample&apos;s name such as topo-doors) instead of tsukuba.</source>
        <translation>Lancer --demo sur ce scénario (un fichier, ou le nom d&apos;un exemple comme topo-doors) au lieu de tsukuba.</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="87"/>
        <source>Open the code placement window on this world file.</source>
        <translation>Ouvrir la fenêtre de placement des codes sur ce fichier de monde.</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="91"/>
        <source>A .waymark project to open.</source>
        <translation>Un projet .waymark à ouvrir.</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="74"/>
        <source>A marker map (waymark-marker-map JSON) to show.</source>
        <translation>Une carte de marqueurs (JSON waymark-marker-map) à afficher.</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="100"/>
        <source>Exit status: 0 the studio was closed, 2 bad usage or a file that cannot be opened.</source>
        <translation>Code de sortie : 0 le studio a été fermé, 2 mauvaise utilisation ou fichier impossible à ouvrir.</translation>
    </message>
</context>
<context>
    <name>waymark::studio::CodePlacementWindow</name>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="58"/>
        <source>Code placement</source>
        <translation>Placement des codes</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="63"/>
        <source>Placement</source>
        <translation>Placement</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="66"/>
        <source>Open world…</source>
        <translation>Ouvrir un monde…</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="68"/>
        <source>Open world</source>
        <translation>Ouvrir un monde</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="68"/>
        <source>Waymark worlds (*.world.json *.json)</source>
        <translation>Mondes Waymark (*.world.json *.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="73"/>
        <source>Save world…</source>
        <translation>Enregistrer le monde…</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="75"/>
        <source>Save world with these codes</source>
        <translation>Enregistrer le monde avec ces codes</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="75"/>
        <source>Waymark worlds (*.world.json)</source>
        <translation>Mondes Waymark (*.world.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="80"/>
        <source>Print codes…</source>
        <translation>Imprimer les codes…</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="90"/>
        <source>Side (m)</source>
        <translation>Côté (m)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="97"/>
        <source>Printed side of the codes: the readable range grows with it (2.5 m for 8 cm)</source>
        <translation>Côté imprimé des codes : la portée de lecture croît avec lui (2,5 m pour 8 cm)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="100"/>
        <source>Codes per place</source>
        <translation>Codes par position</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="104"/>
        <source>How many codes every reachable place should read (2 lets neighbouring observation points share codes)</source>
        <translation>Combien de codes chaque position accessible doit lire (2 permet aux points d’observation voisins de partager des codes)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="107"/>
        <source>At most</source>
        <translation>Au plus</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="111"/>
        <source>any number</source>
        <translation>sans limite</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="112"/>
        <source> codes</source>
        <translation> codes</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="114"/>
        <source>Plan</source>
        <translation>Planifier</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="116"/>
        <source>Propose codes on the walls so that every reachable place reads enough of them (replaces the layout; undoable)</source>
        <translation>Proposer des codes sur les murs pour que chaque position accessible en lise assez (remplace la disposition ; annulable)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="120"/>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="122"/>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="131"/>
        <source>&lt;span style=&apos;color:#e53935&apos;&gt;■&lt;/span&gt; no code &lt;span style=&apos;color:#fb8c00&apos;&gt;■&lt;/span&gt; too few &lt;span style=&apos;color:#43a047&apos;&gt;■&lt;/span&gt; enough — drag codes along the walls, double-click a wall to add one, Delete removes</source>
        <translation>&lt;span style=&apos;color:#e53935&apos;&gt;■&lt;/span&gt; aucun code &lt;span style=&apos;color:#fb8c00&apos;&gt;■&lt;/span&gt; trop peu &lt;span style=&apos;color:#43a047&apos;&gt;■&lt;/span&gt; assez — glissez les codes le long des murs, double-cliquez un mur pour en ajouter un, Suppr enlève</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="142"/>
        <source>Code side %1 cm</source>
        <translation>Côté des codes %1 cm</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="152"/>
        <source>Open a world file to see where its codes are read.</source>
        <translation>Ouvrez un fichier de monde pour voir où ses codes sont lus.</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="155"/>
        <source>Coverage %1 % of %2 places read %3 code(s) or more — %4 codes</source>
        <translation>Couverture : %1 % des %2 positions lisent %3 code(s) ou plus — %4 codes</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="174"/>
        <source>Cannot open %1: %2</source>
        <translation>Impossible d’ouvrir %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="191"/>
        <source>Code placement — %1</source>
        <translation>Placement des codes — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="198"/>
        <source>Open a world first.</source>
        <translation>Ouvrez d’abord un monde.</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="208"/>
        <source>Cannot save %1: %2</source>
        <translation>Impossible d’enregistrer %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="212"/>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/code_placement_window.cpp" line="230"/>
        <source>Plan %n code(s)</source>
        <translation>
            <numerusform>Planifier %n code</numerusform>
            <numerusform>Planifier %n codes</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="254"/>
        <source>Move code %1</source>
        <translation>Déplacer le code %1</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="262"/>
        <source>Add code %1</source>
        <translation>Ajouter le code %1</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="278"/>
        <source>Remove %1</source>
        <translation>Enlever %1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::DemoSession</name>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="99"/>
        <source>waymarkd not found (looked next to waymark, in ../robotd and on PATH; set WAYMARKD to its path)</source>
        <translation>waymarkd introuvable (cherché à côté de waymark, dans ../robotd et dans le PATH ; indiquez son chemin dans WAYMARKD)</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="110"/>
        <source>the simulated robot stopped (exit status %1)</source>
        <translation>le robot simulé s’est arrêté (code de sortie %1)</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="119"/>
        <source>cannot start %1: %2</source>
        <translation>impossible de démarrer %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="122"/>
        <source>Starting the simulated robot…</source>
        <translation>Démarrage du robot simulé…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="137"/>
        <source>Exploring: %1 m driven, %2 junctions reached (at most %3 m)</source>
        <translation>Exploration : %1 m parcourus, %2 intersections atteintes (au plus %3 m)</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="142"/>
        <source>Learning the map: %1 of %2 m driven</source>
        <translation>Apprentissage de la carte : %1 m parcourus sur %2</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="156"/>
        <source>Tour done; building the robot map…</source>
        <translation>Parcours terminé ; construction de la carte du robot…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="190"/>
        <source>learning failed: %1</source>
        <translation>échec de l’apprentissage : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="194"/>
        <source>cannot fetch the map: %1</source>
        <translation>impossible de récupérer la carte : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="159"/>
        <source>Map learned: %1 light records</source>
        <translation>Carte apprise : %1 enregistrements de lampes</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="170"/>
        <source>the simulated robot did not start listening</source>
        <translation>le robot simulé n’a pas commencé à écouter</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="180"/>
        <source>Connecting to the simulated robot on port %1…</source>
        <translation>Connexion au robot simulé sur le port %1…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="205"/>
        <source>Explored; fetching the topological map…</source>
        <translation>Exploration terminée ; récupération de la carte topologique…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="207"/>
        <source>the robot returned no topological map</source>
        <translation>le robot n&apos;a renvoyé aucune carte topologique</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="211"/>
        <source>Explored: %1 junctions</source>
        <translation>Exploré : %1 intersections</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="223"/>
        <source>learn.start refused: %1</source>
        <translation>learn.start refusé : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="225"/>
        <source>Exploring…</source>
        <translation>Exploration…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="225"/>
        <source>Learning the map…</source>
        <translation>Apprentissage de la carte…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="231"/>
        <source>learn.tour refused: %1</source>
        <translation>learn.tour refusé : %1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::Help</name>
    <message>
        <location filename="../app/studio/help_texts.cpp" line="18"/>
        <source>&lt;h3&gt;Waymark studio %1&lt;/h3&gt;&lt;p&gt;Teach indoor robots their routes: the robot map beside the corrected user map, routes, missions, the robot live.&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OpenCV&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;libdmtx&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;QCustomPlot&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;h3&gt;Waymark studio %1&lt;/h3&gt;&lt;p&gt;Apprenez leurs itinéraires aux robots d’intérieur : la carte du robot à côté de la carte utilisateur corrigée, les itinéraires, les missions, le robot en direct.&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OpenCV&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;libdmtx&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;QCustomPlot&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
</context>
<context>
    <name>waymark::studio::MainWindow</name>
    <message>
        <location filename="../app/studio/main_window.cpp" line="101"/>
        <source>Connected to %1</source>
        <translation>Connecté à %1</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="97"/>
        <source>Disconnected: %1</source>
        <translation>Déconnecté : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="100"/>
        <source>Connected to %1 (simulation)</source>
        <translation>Connecté à %1 (simulation)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="106"/>
        <source>%1 refused (%2): %3</source>
        <translation>%1 refusé (%2) : %3</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="113"/>
        <source>Mission %1: %2</source>
        <translation>Mission %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="114"/>
        <source>Mission %1: %2 (%3)</source>
        <translation>Mission %1 : %2 (%3)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="138"/>
        <source>Robot map — learning: %1 light records</source>
        <translation>Carte du robot — apprentissage : %1 enregistrements de lampes</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="141"/>
        <source>Robot map</source>
        <translation>Carte du robot</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="200"/>
        <source>Local view</source>
        <translation>Vue locale</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="211"/>
        <source>Robot console</source>
        <translation>Console du robot</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="215"/>
        <source>Robots</source>
        <translation>Robots</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="228"/>
        <source>Telemetry</source>
        <translation>Télémétrie</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="232"/>
        <source>Log</source>
        <translation>Journal</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="290"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="291"/>
        <source>&amp;New</source>
        <translation>&amp;Nouveau</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="296"/>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="300"/>
        <source>Open project</source>
        <translation>Ouvrir un projet</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="306"/>
        <source>Open &amp;Recent</source>
        <translation>Fichiers &amp;récents</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="314"/>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="316"/>
        <source>Save &amp;As…</source>
        <translation>Enregistrer &amp;sous…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="318"/>
        <source>&amp;Export</source>
        <translation>E&amp;xporter</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="320"/>
        <source>&amp;GeoJSON…</source>
        <translation>&amp;GeoJSON…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="323"/>
        <source>Export GeoJSON</source>
        <translation>Exporter en GeoJSON</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="324"/>
        <source>GeoJSON (*.geojson);;All files (*)</source>
        <translation>GeoJSON (*.geojson);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="334"/>
        <source>&amp;Print codes…</source>
        <translation>&amp;Imprimer des codes…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="336"/>
        <source>Plan code p&amp;lacement…</source>
        <translation>P&amp;lacer les codes…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="339"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="342"/>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="343"/>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="345"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="350"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="351"/>
        <source>&amp;Fit maps</source>
        <translation>&amp;Ajuster les cartes</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="352"/>
        <source>&amp;Reset layout</source>
        <translation>&amp;Réinitialiser la disposition</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="368"/>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="369"/>
        <source>E-STOP</source>
        <translation>ARRÊT D’URGENCE</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="371"/>
        <source>Emergency stop: the robot stops at once (Esc)</source>
        <translation>Arrêt d’urgence : le robot s’arrête immédiatement (Échap)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="374"/>
        <source>E-STOP: not connected to a robot</source>
        <translation>Arrêt d’urgence : aucun robot connecté</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="376"/>
        <source>E-STOP sent</source>
        <translation>Arrêt d’urgence envoyé</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="380"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="381"/>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Raccourcis clavier</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="382"/>
        <source>Keyboard shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="387"/>
        <source>&amp;About Waymark</source>
        <translation>À &amp;propos de Waymark</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="388"/>
        <source>About Waymark</source>
        <translation>À propos de Waymark</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="390"/>
        <source>Main</source>
        <translation>Principale</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="417"/>
        <source>Opened %1</source>
        <translation>%1 ouvert</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="429"/>
        <source>Exported %1</source>
        <translation>%1 exporté</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="440"/>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="452"/>
        <source>Save project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="464"/>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="464"/>
        <source>The project has unsaved changes. Save them?</source>
        <translation>Le projet a des modifications non enregistrées. Les enregistrer ?</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="488"/>
        <source>untitled</source>
        <translation>sans titre</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="489"/>
        <source>%1[*] — Waymark</source>
        <translation>%1[*] — Waymark</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="529"/>
        <source>Mission: %1 segments, %2 jumps, %3 m</source>
        <translation>Mission : %1 segments, %2 sauts, %3 m</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="555"/>
        <location filename="../app/studio/main_window.cpp" line="579"/>
        <source>Demo: %1</source>
        <translation>Démo : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="561"/>
        <source>Demo: map learned (%1 light records, %2 lights after loop closing). Click in the local view to add waypoints.</source>
        <translation>Démo : carte apprise (%1 enregistrements de lampes, %2 lampes après fermeture des boucles). Cliquez dans la vue locale pour ajouter des points de passage.</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="573"/>
        <source>Demo: explored, %1 junctions. Click a branch in the topological map to send the robot there.</source>
        <translation>Démo : exploration terminée, %1 intersections. Cliquez sur une branche de la carte topologique pour y envoyer le robot.</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="153"/>
        <location filename="../app/studio/main_window.cpp" line="159"/>
        <location filename="../app/studio/main_window.cpp" line="568"/>
        <source>from the robot</source>
        <translation>reçue du robot</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="358"/>
        <source>Follow the &amp;robot in the local view</source>
        <translation>Suivre le &amp;robot dans la vue locale</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="363"/>
        <source>While a mission runs, the local view moves along before the robot leaves it</source>
        <translation>Pendant une mission, la vue locale se déplace avant que le robot n’en sorte</translation>
    </message>
</context>
<context>
    <name>waymark::studio::MarkerMapDock</name>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="27"/>
        <location filename="../app/studio/marker_map_dock.cpp" line="118"/>
        <source>Marker map</source>
        <translation>Carte de marqueurs</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="57"/>
        <source>Open &amp;marker map…</source>
        <translation>Ouvrir une carte de &amp;marqueurs…</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="59"/>
        <source>Show a learned marker map (waymark-marker-map JSON)</source>
        <translation>Afficher une carte de marqueurs apprise (JSON waymark-marker-map)</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="62"/>
        <source>Open marker map</source>
        <translation>Ouvrir une carte de marqueurs</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="63"/>
        <source>Marker maps (*.json);;All files (*)</source>
        <translation>Cartes de marqueurs (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="84"/>
        <source>Cannot open the marker map: %1</source>
        <translation>Impossible d’ouvrir la carte de marqueurs : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="117"/>
        <source>Marker map — %1</source>
        <translation>Carte de marqueurs — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="100"/>
        <source>Opened marker map %1: %2 global maps, %3 observation points, %4 codes. Click on it to set a destination.</source>
        <translation>Carte de marqueurs %1 ouverte : %2 cartes globales, %3 points d’observation, %4 codes. Cliquez dessus pour choisir une destination.</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="143"/>
        <source>Open a marker map first (File → Open marker map…).</source>
        <translation>Ouvrez d’abord une carte de marqueurs (Fichier → Ouvrir une carte de marqueurs…).</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="157"/>
        <source>Destination: %1, %2 (map %3)</source>
        <translation>Destination : %1, %2 (carte %3)</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="178"/>
        <source>%1: no path, the observation points there are not linked to the start.</source>
        <translation>%1 : aucun chemin, les points d’observation de cet endroit ne sont pas reliés au départ.</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="191"/>
        <source>from the robot</source>
        <translation>depuis le robot</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="191"/>
        <source>from %1</source>
        <translation>depuis %1</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="192"/>
        <source>%1, %2 via %3</source>
        <translation>%1, %2 par %3</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="199"/>
        <source>No marker map. File → Open marker map… shows one learned in the markers modality.</source>
        <translation>Aucune carte de marqueurs. Fichier → Ouvrir une carte de marqueurs… affiche une carte apprise dans la modalité marqueurs.</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="207"/>
        <source>&lt;span style=&quot;color:%1&quot;&gt;■&lt;/span&gt; map %2: %3 points, %4 codes</source>
        <translation>&lt;span style=&quot;color:%1&quot;&gt;■&lt;/span&gt; carte %2 : %3 points, %4 codes</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="214"/>
        <source>The file holds no global map.</source>
        <translation>Le fichier ne contient aucune carte globale.</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="218"/>
        <source>Global maps are drawn side by side, %1 m apart: their frames are unrelated.</source>
        <translation>Les cartes globales sont dessinées côte à côte, à %1 m d’écart : leurs repères sont indépendants.</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="221"/>
        <source>Arrow: a code, pointing where its face looks. Ring: an observation point. Dashed: points that see a common code. Click to set a destination.</source>
        <translation>Flèche : un code, tournée vers où regarde sa face. Anneau : un point d’observation. Tirets : points qui voient un même code. Cliquez pour choisir une destination.</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="43"/>
        <source>Send the robot here</source>
        <translation>Envoyer le robot ici</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="45"/>
        <source>Upload a mission to the destination clicked on the marker map</source>
        <translation>Téléverser une mission vers la destination cliquée sur la carte des codes</translation>
    </message>
</context>
<context>
    <name>waymark::studio::PrintCodesDialog</name>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="42"/>
        <location filename="../app/studio/print_codes_dialog.cpp" line="187"/>
        <location filename="../app/studio/print_codes_dialog.cpp" line="200"/>
        <location filename="../app/studio/print_codes_dialog.cpp" line="205"/>
        <source>Print codes</source>
        <translation>Imprimer des codes</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="46"/>
        <source>A01-A40 or A01,A05,B10-B12</source>
        <translation>A01-A40 ou A01,A05,B10-B12</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="47"/>
        <source>Labels separated by commas; a range such as A01-A40 keeps the zero padding. Each label once.</source>
        <translation>Étiquettes séparées par des virgules ; une plage comme A01-A40 garde les zéros initiaux. Chaque étiquette une seule fois.</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="54"/>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="55"/>
        <source>Side of the printed symbol itself, without its white border (the “size” of the codes in a world file).</source>
        <translation>Côté du symbole imprimé lui-même, sans sa bordure blanche (la « size » des codes d’un fichier de monde).</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="59"/>
        <source>10 × 10 (up to 3 characters)</source>
        <translation>10 × 10 (jusqu’à 3 caractères)</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="60"/>
        <source>Automatic (smallest that fits each label)</source>
        <translation>Automatique (le plus petit qui contient chaque étiquette)</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="64"/>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="65"/>
        <source>Letter</source>
        <translation>Lettre US</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="70"/>
        <source>&amp;Labels:</source>
        <translation>&amp;Étiquettes :</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="71"/>
        <source>&amp;Side:</source>
        <translation>&amp;Côté :</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="72"/>
        <source>S&amp;ymbol:</source>
        <translation>S&amp;ymbole :</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="73"/>
        <source>P&amp;aper:</source>
        <translation>P&amp;apier :</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="78"/>
        <source>Print at actual size (100 %), not “fit to page”, so that the codes have exactly this side.</source>
        <translation>Imprimez en taille réelle (100 %), pas « ajuster à la page », pour que les codes aient exactement ce côté.</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="83"/>
        <source>Pre&amp;view…</source>
        <translation>Aperç&amp;u…</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="84"/>
        <source>&amp;Print…</source>
        <translation>Im&amp;primer…</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="135"/>
        <source>Labels: %1</source>
        <translation>Étiquettes : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="142"/>
        <source>Label %1 does not fit a 10 × 10 code. Use shorter labels (3 characters, a pair of digits counting as one) or the automatic symbol size.</source>
        <translation>L’étiquette %1 ne tient pas dans un code 10 × 10. Utilisez des étiquettes plus courtes (3 caractères, une paire de chiffres comptant pour un) ou la taille de symbole automatique.</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="160"/>
        <source>Codes: %1 — per page: %2 — pages: %3</source>
        <translation>Codes : %1 — par page : %2 — pages : %3</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="205"/>
        <source>Printing failed: %1</source>
        <translation>Échec de l’impression : %1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::ProjectDocument</name>
    <message>
        <location filename="../app/studio/project_document.cpp" line="65"/>
        <source>%1: cannot open: %2</source>
        <translation>%1 : impossible d’ouvrir : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="78"/>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="92"/>
        <source>%1: /loop_pairs: %2</source>
        <translation>%1 : /loop_pairs : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="102"/>
        <source>%1: /user_map: %2</source>
        <translation>%1 : /user_map : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="131"/>
        <source>Nothing to export: learn or open a map first</source>
        <translation>Rien à exporter : apprenez ou ouvrez d’abord une carte</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="139"/>
        <source>Cannot export: %1</source>
        <translation>Export impossible : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="144"/>
        <source>%1: cannot export: %2</source>
        <translation>%1 : export impossible : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="168"/>
        <source>%1: cannot save: %2</source>
        <translation>%1 : impossible d’enregistrer : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="238"/>
        <source>No map yet: learn one or open a project.</source>
        <translation>Pas encore de carte : apprenez-en une ou ouvrez un projet.</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="240"/>
        <source>No route.</source>
        <translation>Pas d’itinéraire.</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="242"/>
        <source>Route &quot;%1&quot;: click at least two waypoints in the local view.</source>
        <translation>Itinéraire « %1 » : cliquez au moins deux points de passage dans la vue locale.</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="249"/>
        <location filename="../app/studio/project_document.cpp" line="251"/>
        <source>Cannot convert the route: %1</source>
        <translation>Impossible de convertir l’itinéraire : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="301"/>
        <source>Route %1</source>
        <translation>Itinéraire %1</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="366"/>
        <source>No robot map.</source>
        <translation>Pas de carte du robot.</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="371"/>
        <source>Pick two different light records.</source>
        <translation>Choisissez deux enregistrements de lampe différents.</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="379"/>
        <source>Close loop %1–%2</source>
        <translation>Fermer la boucle %1–%2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="395"/>
        <source>Remove loop pair</source>
        <translation>Retirer la paire de boucle</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="426"/>
        <source>Cannot name %1 “%2”: that is already the label of another node.</source>
        <translation>Impossible de nommer %1 « %2 » : c’est déjà l’étiquette d’un autre nœud.</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotConsole</name>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="46"/>
        <source>Connection</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="55"/>
        <source>none on loopback</source>
        <translation>aucun en boucle locale</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="56"/>
        <source>Host</source>
        <translation>Hôte</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="57"/>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="58"/>
        <source>Token</source>
        <translation>Jeton</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="59"/>
        <source>TLS (pin the robot&apos;s certificate)</source>
        <translation>TLS (épingler le certificat du robot)</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="61"/>
        <source>Encrypt the connection; the first time, compare the robot&apos;s certificate fingerprint with the one waymarkd logs, then it is remembered</source>
        <translation>Chiffrer la connexion ; la première fois, comparez l&apos;empreinte du certificat du robot avec celle que waymarkd journalise, elle est ensuite mémorisée</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="65"/>
        <source>Connect</source>
        <translation>Connecter</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="66"/>
        <source>Disconnect</source>
        <translation>Déconnecter</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="72"/>
        <source>Learning</source>
        <translation>Apprentissage</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="74"/>
        <source>Start learning</source>
        <translation>Démarrer l’apprentissage</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="75"/>
        <source>Stop and fetch map</source>
        <translation>Arrêter et récupérer la carte</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="80"/>
        <source>Corridor junctions (topological)</source>
        <translation>Jonctions de couloirs (topologique)</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="81"/>
        <source>The robot chooses its points</source>
        <translation>Le robot choisit ses points</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="83"/>
        <source>Markers: the robot explores on its own, stops where it reads codes and says when no place is left (learn.start mode auto)</source>
        <translation>Codes : le robot explore seul, s’arrête là où il lit des codes et signale quand il ne reste aucun endroit (learn.start mode auto)</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="87"/>
        <location filename="../app/studio/robot_console.cpp" line="103"/>
        <source>crossing label</source>
        <translation>nom du croisement</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="88"/>
        <location filename="../app/studio/robot_console.cpp" line="104"/>
        <source>Mark crossing</source>
        <translation>Marquer le croisement</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="95"/>
        <source>Teleop: click here, then drive with the arrow keys.</source>
        <translation>Téléopération : cliquez ici, puis conduisez avec les flèches.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="115"/>
        <source>The robot&apos;s exploration report is unreadable: %1</source>
        <translation>Le rapport d’exploration du robot est illisible : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="121"/>
        <source>The robot explored on its own: %1 observation points, %2 codes. Stop and fetch the map.</source>
        <translation>Le robot a exploré seul : %1 points d’observation, %2 codes. Arrêtez et récupérez la carte.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="128"/>
        <source>Mission</source>
        <translation>Mission</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="130"/>
        <source>Robot is at route start</source>
        <translation>Le robot est au départ de l’itinéraire</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="131"/>
        <source>Tell the robot its pose is the start of the converted mission</source>
        <translation>Indiquer au robot que sa pose est le départ de la mission convertie</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="132"/>
        <source>Upload</source>
        <translation>Envoyer</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="133"/>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="134"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="135"/>
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="136"/>
        <source>Abort</source>
        <translation>Abandonner</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="183"/>
        <source>Topological map received.</source>
        <translation>Carte topologique reçue.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="187"/>
        <source>Robot map received.</source>
        <translation>Carte du robot reçue.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="294"/>
        <source>Uploading…</source>
        <translation>Envoi…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="301"/>
        <source>Upload refused: %1</source>
        <translation>Envoi refusé : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="318"/>
        <source>Mission %1 uploaded; reading it back…</source>
        <translation>Mission %1 envoyée ; relecture…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="330"/>
        <source>the read-back digest is not that of the read-back text</source>
        <translation>l’empreinte relue n’est pas celle du texte relu</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="332"/>
        <source>the robot stored a different mission than the one sent</source>
        <translation>le robot a enregistré une autre mission que celle envoyée</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="338"/>
        <source>Mission %1 NOT verified: %2</source>
        <translation>Mission %1 NON vérifiée : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="344"/>
        <source>✔ Mission %1 verified: the robot holds what was sent</source>
        <translation>✔ Mission %1 vérifiée : le robot détient ce qui a été envoyé</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="349"/>
        <source>Mission %1 verified but not started: %2</source>
        <translation>Mission %1 vérifiée mais non démarrée : %2</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="352"/>
        <source>Mission %1 verified and started.</source>
        <translation>Mission %1 vérifiée et démarrée.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="355"/>
        <source>Mission %1 uploaded and verified; press Start.</source>
        <translation>Mission %1 envoyée et vérifiée ; appuyez sur Démarrer.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="444"/>
        <source>Unknown robot</source>
        <translation>Robot inconnu</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="445"/>
        <source>The robot %1 is not in your list of known robots.</source>
        <translation>Le robot %1 n&apos;est pas dans votre liste de robots connus.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="449"/>
        <source>Its certificate&apos;s SHA-256 fingerprint is
%1

Compare it with the one the robot shows (waymarkd logs it when it starts). Trust this robot and remember it?</source>
        <translation>L&apos;empreinte SHA-256 de son certificat est
%1

Comparez-la avec celle qu&apos;affiche le robot (waymarkd la journalise au démarrage). Faire confiance à ce robot et le mémoriser ?</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="78"/>
        <source>Ceiling lights</source>
        <translation>Plafonniers</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="79"/>
        <source>DataMatrix codes</source>
        <translation>Codes DataMatrix</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="102"/>
        <source>observation point (empty: automatic)</source>
        <translation>point d&apos;observation (vide : automatique)</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="104"/>
        <source>Mark observation point</source>
        <translation>Marquer le point d&apos;observation</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="176"/>
        <source>Marker map received.</source>
        <translation>Carte des codes reçue.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="200"/>
        <source>Head sweep at the observation point…</source>
        <translation>Balayage de la tête au point d&apos;observation…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="203"/>
        <source>Observation point %1 mapped: %2 codes.</source>
        <translation>Point d&apos;observation %1 cartographié : %2 codes.</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotLink</name>
    <message>
        <location filename="../app/link/robot_link.cpp" line="79"/>
        <source>robot refused hello: %1</source>
        <translation>le robot a refusé hello : %1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="87"/>
        <source>bad hello reply: %1</source>
        <translation>réponse à hello invalide : %1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="39"/>
        <source>connection closed by the robot</source>
        <translation>connexion fermée par le robot</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="52"/>
        <source>TLS handshake failed (%1): is the robot serving TLS? A plain robot is reached with the TLS box unticked</source>
        <translation>échec de la négociation TLS (%1) : le robot sert-il TLS ? Un robot sans TLS se joint avec la case TLS décochée</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="132"/>
        <source>the robot %1 sent no certificate</source>
        <translation>le robot %1 n&apos;a envoyé aucun certificat</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="143"/>
        <source>cannot read the known robots: %1</source>
        <translation>impossible de lire les robots connus : %1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="153"/>
        <source>the certificate of %1 has CHANGED: %2 trusts SHA-256 %3, the robot now shows %4. Someone may be impersonating the robot; if it was given a new certificate, remove its line from that file.</source>
        <translation>le certificat de %1 a CHANGÉ : %2 fait confiance au SHA-256 %3, le robot montre maintenant %4. Quelqu&apos;un se fait peut-être passer pour le robot ; s&apos;il a reçu un nouveau certificat, supprimez sa ligne de ce fichier.</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="164"/>
        <source>the robot %1 was not trusted (certificate SHA-256 %2)</source>
        <translation>le robot %1 n&apos;a pas été approuvé (certificat SHA-256 %2)</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="172"/>
        <source>trusted for this session, but not remembered: %1</source>
        <translation>approuvé pour cette session, mais non mémorisé : %1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="192"/>
        <location filename="../app/link/robot_link.cpp" line="200"/>
        <source>disconnected</source>
        <translation>déconnecté</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="238"/>
        <source>unreadable data from the robot: %1</source>
        <translation>données illisibles du robot : %1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="247"/>
        <source>robot error: %1</source>
        <translation>erreur du robot : %1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotMapDock</name>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="22"/>
        <source>Robot map</source>
        <translation>Carte du robot</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="33"/>
        <source>Pick loop pair…</source>
        <translation>Choisir une paire de boucle…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="34"/>
        <source>Click two records of one physical light in the robot map</source>
        <translation>Cliquez deux enregistrements d’une même lampe dans la carte du robot</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="37"/>
        <source>Remove pair</source>
        <translation>Retirer la paire</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="112"/>
        <source>Route health: at most %1 m without a mapped light (limit %2 m)</source>
        <translation>Santé de l’itinéraire : au plus %1 m sans lampe cartographiée (limite %2 m)</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="121"/>
        <source>⚠ segment %1 (step %2): %3 m without a mapped light (limit %4 m), %5 lights passed</source>
        <translation>⚠ segment %1 (étape %2) : %3 m sans lampe cartographiée (limite %4 m), %5 lampes passées</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="135"/>
        <source>Click the first record of the light in the robot map.</source>
        <translation>Cliquez le premier enregistrement de la lampe dans la carte du robot.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="143"/>
        <source>No light record there; click closer to a light.</source>
        <translation>Aucun enregistrement de lampe ici ; cliquez plus près d’une lampe.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="148"/>
        <source>First record %1; now click the other record of the same light.</source>
        <translation>Premier enregistrement %1 ; cliquez maintenant l’autre enregistrement de la même lampe.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="155"/>
        <source>Loop %1–%2 closed; user map recomputed.</source>
        <translation>Boucle %1–%2 fermée ; carte utilisateur recalculée.</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="157"/>
        <source>Cannot close the loop %1–%2: %3</source>
        <translation>Impossible de fermer la boucle %1–%2 : %3</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotStatusBar</name>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="17"/>
        <location filename="../app/studio/robot_status_bar.cpp" line="32"/>
        <source>Disconnected</source>
        <translation>Déconnecté</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="18"/>
        <source>Robot: —</source>
        <translation>Robot : —</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="21"/>
        <location filename="../app/studio/robot_status_bar.cpp" line="57"/>
        <source>Mission %p%</source>
        <translation>Mission %p %</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="35"/>
        <source>Connecting…</source>
        <translation>Connexion…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="39"/>
        <source>Connected to %1</source>
        <translation>Connecté à %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="40"/>
        <source>Connected to %1 over TLS</source>
        <translation>Connecté à %1 en TLS</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="43"/>
        <source>Plain TCP: not encrypted</source>
        <translation>TCP simple : non chiffré</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="44"/>
        <source>Certificate SHA-256 %1</source>
        <translation>Certificat SHA-256 %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="53"/>
        <source>Robot: %1</source>
        <translation>Robot : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="65"/>
        <source>Learning %p%</source>
        <translation>Apprentissage %p %</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotsDock</name>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="29"/>
        <source>name</source>
        <translation>nom</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="32"/>
        <source>host:port, e.g. 127.0.0.1:7600</source>
        <translation>hôte:port, par ex. 127.0.0.1:7600</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="36"/>
        <source>token (not saved)</source>
        <translation>jeton (non enregistré)</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="37"/>
        <source>The robot&apos;s token, when it requires one: kept until the studio closes, never written to the project</source>
        <translation>Le jeton du robot, s’il en exige un : gardé jusqu’à la fermeture du studio, jamais écrit dans le projet</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="39"/>
        <source>Add</source>
        <translation>Ajouter</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="41"/>
        <source>Remove</source>
        <translation>Retirer</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="43"/>
        <source>Drive this robot</source>
        <translation>Piloter ce robot</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="45"/>
        <source>Connect the robot console to the selected robot as its controller: missions go to it</source>
        <translation>Connecter la console du robot au robot choisi comme contrôleur : les missions lui sont envoyées</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Link</source>
        <translation>Liaison</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Mission</source>
        <translation>Mission</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="135"/>
        <source>Give a name and HOST:PORT</source>
        <translation>Donnez un nom et HÔTE:PORT</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="140"/>
        <source>A robot of this name is listed already</source>
        <translation>Un robot de ce nom est déjà dans la liste</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="175"/>
        <source>connected</source>
        <translation>connecté</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="176"/>
        <location filename="../app/studio/robots_dock.cpp" line="228"/>
        <source>connecting</source>
        <translation>connexion</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="235"/>
        <source>no map</source>
        <translation>pas de carte</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="237"/>
        <source>another map</source>
        <translation>une autre carte</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RouteDock</name>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="18"/>
        <source>Route</source>
        <translation>Itinéraire</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="30"/>
        <source>route name</source>
        <translation>nom de l’itinéraire</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="31"/>
        <source>New route</source>
        <translation>Nouvel itinéraire</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="32"/>
        <source>Up</source>
        <translation>Monter</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="33"/>
        <source>Down</source>
        <translation>Descendre</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="34"/>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="38"/>
        <source>Route %1</source>
        <translation>Itinéraire %1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::TopoMapDock</name>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="28"/>
        <location filename="../app/studio/topo_map_dock.cpp" line="213"/>
        <source>Topological map</source>
        <translation>Carte topologique</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="40"/>
        <source>Open…</source>
        <translation>Ouvrir…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="41"/>
        <source>Save map…</source>
        <translation>Enregistrer la carte…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="43"/>
        <source>Write the map with its node names (waymark-topo-map JSON)</source>
        <translation>Écrire la carte avec les noms de ses nœuds (JSON waymark-topo-map)</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="44"/>
        <source>Send the robot here</source>
        <translation>Envoyer le robot ici</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="47"/>
        <source>Upload a topological mission to the place clicked on a branch</source>
        <translation>Téléverser une mission topologique vers l’endroit cliqué sur une branche</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="59"/>
        <source>&lt;b&gt;Belief&lt;/b&gt; (localisation, one bar per state)</source>
        <translation>&lt;b&gt;Croyance&lt;/b&gt; (localisation, une barre par état)</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="65"/>
        <source>Open &amp;topological map…</source>
        <translation>Ouvrir une carte &amp;topologique…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="67"/>
        <source>Show a learned topological map (waymark-topo-map JSON)</source>
        <translation>Afficher une carte topologique apprise (JSON waymark-topo-map)</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="70"/>
        <source>Open topological map</source>
        <translation>Ouvrir une carte topologique</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="71"/>
        <location filename="../app/studio/topo_map_dock.cpp" line="83"/>
        <source>Topological maps (*.json);;All files (*)</source>
        <translation>Cartes topologiques (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="75"/>
        <source>&amp;Topological map…</source>
        <translation>Carte &amp;topologique…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="77"/>
        <source>Save the topological map with its node names</source>
        <translation>Enregistrer la carte topologique avec les noms de ses nœuds</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="82"/>
        <source>Save topological map</source>
        <translation>Enregistrer la carte topologique</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="137"/>
        <source>Cannot open the topological map: %1</source>
        <translation>Impossible d’ouvrir la carte topologique : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="152"/>
        <source>Cannot save the topological map: %1</source>
        <translation>Impossible d’enregistrer la carte topologique : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="157"/>
        <source>Saved the topological map to %1</source>
        <translation>Carte topologique enregistrée dans %1</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="165"/>
        <source>Opened topological map %1: %2 nodes, %3 branches, %4 unexplored. Click a branch to set a destination, double-click a node to name it.</source>
        <translation>Carte topologique %1 ouverte : %2 nœuds, %3 branches, %4 inexplorées. Cliquez sur une branche pour choisir une destination, double-cliquez sur un nœud pour le nommer.</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="195"/>
        <source>No topological map. File → Open topological map… shows one learned in the topo modality.</source>
        <translation>Aucune carte topologique. Fichier → Ouvrir une carte topologique… en affiche une apprise dans la modalité topo.</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="200"/>
        <source>%1 nodes, %2 branches, %3 unexplored stubs</source>
        <translation>%1 nœuds, %2 branches, %3 amorces inexplorées</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="205"/>
        <source>Disc: a junction, one spoke per outlet; Yk: its corridor type arriving eastward (+x). Dashed “?”: unexplored. Arrow: the robot. Click a branch to set a destination; double-click a node to name it.</source>
        <translation>Disque : une jonction, un rayon par issue ; Yk : son type de couloir en arrivant vers l’est (+x). Tirets « ? » : inexploré. Flèche : le robot. Cliquez sur une branche pour choisir une destination ; double-cliquez sur un nœud pour le nommer.</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="256"/>
        <source>Destination: %1 m from %2 toward %3. “Send the robot here” uploads it.</source>
        <translation>Destination : à %1 m de %2 en direction de %3. « Envoyer le robot ici » la téléverse.</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="265"/>
        <source>Name node</source>
        <translation>Nommer le nœud</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="266"/>
        <source>Name of %1 (empty: %2):</source>
        <translation>Nom de %1 (vide : %2) :</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="218"/>
        <source>Topological map — %1</source>
        <translation>Carte topologique — %1</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::LocalViewWidget</name>
    <message>
        <location filename="../widgets/local_view_widget.cpp" line="161"/>
        <source>%1 (record %2)</source>
        <translation>%1 (enregistrement %2)</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::MarkerMapScene</name>
    <message>
        <location filename="../widgets/marker_map_scene.cpp" line="363"/>
        <source>map %1</source>
        <translation>carte %1</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::MissionStepsModel</name>
    <message>
        <location filename="../widgets/route_models.cpp" line="137"/>
        <source>segment</source>
        <translation>segment</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="152"/>
        <source>jump</source>
        <translation>saut</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="158"/>
        <source>rotation %1°</source>
        <translation>rotation %1°</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="169"/>
        <source>#</source>
        <translation>n°</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="171"/>
        <source>Step</source>
        <translation>Étape</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="173"/>
        <source>From</source>
        <translation>De</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="175"/>
        <source>To</source>
        <translation>À</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="177"/>
        <source>Landmarks</source>
        <translation>Amers</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::RouteTableModel</name>
    <message>
        <location filename="../widgets/route_models.cpp" line="52"/>
        <source>(any)</source>
        <translation>(au choix)</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="69"/>
        <source>#</source>
        <translation>n°</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="71"/>
        <source>Light</source>
        <translation>Lampe</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="73"/>
        <source>Instance</source>
        <translation>Enregistrement</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="75"/>
        <source>Offset x (m)</source>
        <translation>Décalage x (m)</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="77"/>
        <source>Offset y (m)</source>
        <translation>Décalage y (m)</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::TelemetryPlot</name>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="29"/>
        <source>robot time (s)</source>
        <translation>temps du robot (s)</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="30"/>
        <source>m, m/s</source>
        <translation>m, m/s</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="32"/>
        <location filename="../widgets/telemetry_plot.cpp" line="40"/>
        <source>corrections</source>
        <translation>corrections</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="34"/>
        <source>pose error (m)</source>
        <translation>erreur de pose (m)</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="37"/>
        <source>speed (m/s)</source>
        <translation>vitesse (m/s)</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::TopoBeliefBars</name>
    <message>
        <location filename="../widgets/topo_belief_bars.cpp" line="51"/>
        <source>No belief: the robot is not localising.</source>
        <translation>Aucune croyance : le robot ne se localise pas.</translation>
    </message>
    <message>
        <location filename="../widgets/topo_belief_bars.cpp" line="82"/>
        <source>and %1 more states</source>
        <translation>et %1 autres états</translation>
    </message>
</context>
</TS>
