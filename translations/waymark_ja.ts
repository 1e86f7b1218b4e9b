<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja">
<context>
    <name>CodeSheet</name>
    <message>
        <location filename="../widgets/code_sheet.cpp" line="241"/>
        <source>Waymark codes — page %1/%2 — side %3 cm</source>
        <translation>Waymark コード — ページ %1/%2 — 一辺 %3 cm</translation>
    </message>
    <message>
        <location filename="../widgets/code_sheet.cpp" line="321"/>
        <source>cannot paint on the output device</source>
        <translation>出力デバイスに描画できません</translation>
    </message>
    <message>
        <location filename="../widgets/code_sheet.cpp" line="334"/>
        <source>the output device refused a new page</source>
        <translation>出力デバイスが新しいページを受け付けませんでした</translation>
    </message>
</context>
<context>
    <name>MissionStates</name>
    <message>
        <location filename="../app/studio/state_names.cpp" line="28"/>
        <source>running</source>
        <translation>実行中</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="30"/>
        <source>done</source>
        <translation>完了</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="32"/>
        <source>aborted</source>
        <translation>中止</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="34"/>
        <source>failed</source>
        <translation>失敗</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/studio/main_window.cpp" line="62"/>
        <source>Waymark projects (*.waymark);;All files (*)</source>
        <translation>Waymark プロジェクト (*.waymark);;すべてのファイル (*)</translation>
    </message>
    <message>
        <location filename="../widgets/map_scenes.cpp" line="263"/>
        <source>%1 m without a mapped light (limit %2 m)</source>
        <translation>地図上の照明なしで %1 m(上限 %2 m)</translation>
    </message>
    <message>
        <location filename="../widgets/map_scenes.cpp" line="366"/>
        <source>The local view&apos;s window in the robot map</source>
        <translation>ロボット地図上のローカルビューの範囲</translation>
    </message>
</context>
<context>
    <name>RobotStates</name>
    <message>
        <location filename="../app/studio/state_names.cpp" line="11"/>
        <source>idle</source>
        <translation>待機中</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="13"/>
        <source>learning</source>
        <translation>学習中</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="15"/>
        <source>navigating</source>
        <translation>走行中</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="17"/>
        <source>paused</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <location filename="../app/studio/state_names.cpp" line="19"/>
        <source>stopped</source>
        <translation>停止</translation>
    </message>
</context>
<context>
    <name>TopoMapView</name>
    <message>
        <location filename="../widgets/topo_map_items.cpp" line="178"/>
        <source>Unexplored corridor</source>
        <translation>未探索の通路</translation>
    </message>
</context>
<context>
    <name>UndoCommands</name>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="43"/>
        <source>Add waypoint</source>
        <translation>経由点を追加</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="51"/>
        <source>Move waypoint %1</source>
        <translation>経由点 %1 を移動</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="67"/>
        <source>Delete waypoint %1</source>
        <translation>経由点 %1 を削除</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="74"/>
        <source>Reorder waypoints</source>
        <translation>経由点を並べ替え</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="83"/>
        <source>Rename route</source>
        <translation>ルート名を変更</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="89"/>
        <source>Add route</source>
        <translation>ルートを追加</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="96"/>
        <source>Add robot %1</source>
        <translation>ロボット %1 を追加</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="103"/>
        <source>Remove robot %1</source>
        <translation>ロボット %1 を削除</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="110"/>
        <source>Delete route</source>
        <translation>ルートを削除</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="130"/>
        <source>Use learned map</source>
        <translation>学習した地図を使用</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="148"/>
        <source>Set marker map</source>
        <translation>マーカー地図を設定</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="167"/>
        <source>Rename node %1</source>
        <translation>ノード %1 の名前を変更</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="136"/>
        <source>Route 1</source>
        <translation>ルート 1</translation>
    </message>
    <message>
        <location filename="../app/studio/undo_commands.cpp" line="156"/>
        <source>Set topological map</source>
        <translation>トポロジカルマップを設定</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="57"/>
        <source>Waymark studio: map editor and mission console for landmark robots.</source>
        <translation>Waymark スタジオ：ランドマーク型ロボットの地図エディタとミッションコンソール。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="63"/>
        <source>Start a simulated robot, learn its map and connect.</source>
        <translation>模擬ロボットを起動し、地図を学習して接続します。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="66"/>
        <source>Simulation speed-up for --demo (default 10).</source>
        <translation>--demo のシミュレーション倍速（既定値 10）。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="70"/>
        <source>User interface language (fr, ja, en).</source>
        <translation>表示言語（fr、ja、en）。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="78"/>
        <source>A topological map (waymark-topo-map JSON) to show.</source>
        <translation>表示するトポロジカルマップ（waymark-topo-map JSON）。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="82"/>
        <source>Run --demo on this scenario (a file, or a sample&apos;s name such as topo-doors) instead of tsukuba.</source>
        <translation>tsukuba の代わりにこのシナリオ（ファイル、または topo-doors などのサンプル名）で --demo を実行します。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="87"/>
        <source>Open the code placement window on this world file.</source>
        <translation>このワールドファイルでコード配置ウィンドウを開く。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="91"/>
        <source>A .waymark project to open.</source>
        <translation>開く .waymark プロジェクト。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="74"/>
        <source>A marker map (waymark-marker-map JSON) to show.</source>
        <translation>表示するマーカーマップ（waymark-marker-map JSON）。</translation>
    </message>
    <message>
        <location filename="../app/studio/studio_app.cpp" line="100"/>
        <source>Exit status: 0 the studio was closed, 2 bad usage or a file that cannot be opened.</source>
        <translation>終了ステータス: 0 スタジオが閉じられた、2 使い方の誤りまたは開けないファイル。</translation>
    </message>
</context>
<context>
    <name>waymark::studio::CodePlacementWindow</name>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="58"/>
        <source>Code placement</source>
        <translation>コード配置</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="63"/>
        <source>Placement</source>
        <translation>配置</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="66"/>
        <source>Open world…</source>
        <translation>ワールドを開く…</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="68"/>
        <source>Open world</source>
        <translation>ワールドを開く</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="68"/>
        <source>Waymark worlds (*.world.json *.json)</source>
        <translation>Waymark ワールド (*.world.json *.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="73"/>
        <source>Save world…</source>
        <translation>ワールドを保存…</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="75"/>
        <source>Save world with these codes</source>
        <translation>このコード配置でワールドを保存</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="75"/>
        <source>Waymark worlds (*.world.json)</source>
        <translation>Waymark ワールド (*.world.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="80"/>
        <source>Print codes…</source>
        <translation>コードを印刷…</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="90"/>
        <source>Side (m)</source>
        <translation>一辺 (m)</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="97"/>
        <source>Printed side of the codes: the readable range grows with it (2.5 m for 8 cm)</source>
        <translation>印刷するコードの一辺：読み取り距離はこれに比例します（8 cm で 2.5 m）</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="100"/>
        <source>Codes per place</source>
        <translation>地点あたりのコード数</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="104"/>
        <source>How many codes every reachable place should read (2 lets neighbouring observation points share codes)</source>
        <translation>到達可能な各地点で読めるべきコードの数（2 にすると隣接する観測点がコードを共有できます）</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="107"/>
        <source>At most</source>
        <translation>最大</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="111"/>
        <source>any number</source>
        <translation>制限なし</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="112"/>
        <source> codes</source>
        <translation> 個</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="114"/>
        <source>Plan</source>
        <translation>計画</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="116"/>
        <source>Propose codes on the walls so that every reachable place reads enough of them (replaces the layout; undoable)</source>
        <translation>到達可能なすべての地点で十分なコードが読めるよう壁にコードを提案します（配置を置き換えます。元に戻せます）</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="120"/>
        <source>Undo</source>
        <translation>元に戻す</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="122"/>
        <source>Redo</source>
        <translation>やり直す</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="131"/>
        <source>&lt;span style=&apos;color:#e53935&apos;&gt;■&lt;/span&gt; no code &lt;span style=&apos;color:#fb8c00&apos;&gt;■&lt;/span&gt; too few &lt;span style=&apos;color:#43a047&apos;&gt;■&lt;/span&gt; enough — drag codes along the walls, double-click a wall to add one, Delete removes</source>
        <translation>&lt;span style=&apos;color:#e53935&apos;&gt;■&lt;/span&gt; コードなし &lt;span style=&apos;color:#fb8c00&apos;&gt;■&lt;/span&gt; 不足 &lt;span style=&apos;color:#43a047&apos;&gt;■&lt;/span&gt; 十分 — コードは壁に沿ってドラッグ、壁をダブルクリックで追加、Delete で削除</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="142"/>
        <source>Code side %1 cm</source>
        <translation>コードの一辺 %1 cm</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="152"/>
        <source>Open a world file to see where its codes are read.</source>
        <translation>ワールドファイルを開くと、コードが読める場所が表示されます。</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="155"/>
        <source>Coverage %1 % of %2 places read %3 code(s) or more — %4 codes</source>
        <translation>カバー率：%2 地点の %1 % が %3 個以上のコードを読めます — コード %4 個</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="174"/>
        <source>Cannot open %1: %2</source>
        <translation>%1 を開けません：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="191"/>
        <source>Code placement — %1</source>
        <translation>コード配置 — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="198"/>
        <source>Open a world first.</source>
        <translation>先にワールドを開いてください。</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="208"/>
        <source>Cannot save %1: %2</source>
        <translation>%1 を保存できません：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="212"/>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/code_placement_window.cpp" line="230"/>
        <source>Plan %n code(s)</source>
        <translation>
            <numerusform>%n 個のコードを計画</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="254"/>
        <source>Move code %1</source>
        <translation>コード %1 を移動</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="262"/>
        <source>Add code %1</source>
        <translation>コード %1 を追加</translation>
    </message>
    <message>
        <location filename="../app/studio/code_placement_window.cpp" line="278"/>
        <source>Remove %1</source>
        <translation>%1 を削除</translation>
    </message>
</context>
<context>
    <name>waymark::studio::DemoSession</name>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="99"/>
        <source>waymarkd not found (looked next to waymark, in ../robotd and on PATH; set WAYMARKD to its path)</source>
        <translation>waymarkd が見つかりません（waymark と同じ場所、../robotd、PATH を探しました。WAYMARKD にパスを設定してください）</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="110"/>
        <source>the simulated robot stopped (exit status %1)</source>
        <translation>模擬ロボットが停止しました（終了コード %1）</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="119"/>
        <source>cannot start %1: %2</source>
        <translation>%1 を起動できません：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="122"/>
        <source>Starting the simulated robot…</source>
        <translation>模擬ロボットを起動中…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="137"/>
        <source>Exploring: %1 m driven, %2 junctions reached (at most %3 m)</source>
        <translation>探索中：%1 m 走行、%2 個の分岐点に到達（最大 %3 m）</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="142"/>
        <source>Learning the map: %1 of %2 m driven</source>
        <translation>地図を学習中：%2 m 中 %1 m 走行</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="156"/>
        <source>Tour done; building the robot map…</source>
        <translation>走行完了。ロボット地図を作成中…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="190"/>
        <source>learning failed: %1</source>
        <translation>学習に失敗しました：%1</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="194"/>
        <source>cannot fetch the map: %1</source>
        <translation>地図を取得できません：%1</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="159"/>
        <source>Map learned: %1 light records</source>
        <translation>地図を学習しました：照明の記録 %1 件</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="170"/>
        <source>the simulated robot did not start listening</source>
        <translation>模擬ロボットが待ち受けを開始しませんでした</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="180"/>
        <source>Connecting to the simulated robot on port %1…</source>
        <translation>ポート %1 の模擬ロボットに接続中…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="205"/>
        <source>Explored; fetching the topological map…</source>
        <translation>探索完了。トポロジカルマップを取得しています…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="207"/>
        <source>the robot returned no topological map</source>
        <translation>ロボットはトポロジカルマップを返しませんでした</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="211"/>
        <source>Explored: %1 junctions</source>
        <translation>探索完了：分岐点 %1 個</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="223"/>
        <source>learn.start refused: %1</source>
        <translation>learn.start が拒否されました：%1</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="225"/>
        <source>Exploring…</source>
        <translation>探索中…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="225"/>
        <source>Learning the map…</source>
        <translation>地図を学習中…</translation>
    </message>
    <message>
        <location filename="../app/studio/demo_session.cpp" line="231"/>
        <source>learn.tour refused: %1</source>
        <translation>learn.tour が拒否されました：%1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::Help</name>
    <message>
        <location filename="../app/studio/help_texts.cpp" line="18"/>
        <source>&lt;h3&gt;Waymark studio %1&lt;/h3&gt;&lt;p&gt;Teach indoor robots their routes: the robot map beside the corrected user map, routes, missions, the robot live.&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OpenCV&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;libdmtx&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;QCustomPlot&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;h3&gt;Waymark studio %1&lt;/h3&gt;&lt;p&gt;屋内ロボットに経路を教える: 補正済みユーザー地図の隣にロボット地図、経路、ミッション、ライブのロボット。&lt;/p&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;OpenCV&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;libdmtx&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;QCustomPlot&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
</context>
<context>
    <name>waymark::studio::MainWindow</name>
    <message>
        <location filename="../app/studio/main_window.cpp" line="101"/>
        <source>Connected to %1</source>
        <translation>%1 に接続済み</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="97"/>
        <source>Disconnected: %1</source>
        <translation>切断されました：%1</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="100"/>
        <source>Connected to %1 (simulation)</source>
        <translation>%1 に接続済み（シミュレーション）</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="106"/>
        <source>%1 refused (%2): %3</source>
        <translation>%1 が拒否されました（%2）：%3</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="113"/>
        <source>Mission %1: %2</source>
        <translation>ミッション %1：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="114"/>
        <source>Mission %1: %2 (%3)</source>
        <translation>ミッション %1：%2（%3）</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="138"/>
        <source>Robot map — learning: %1 light records</source>
        <translation>ロボット地図 — 学習中: 照明記録 %1 件</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="141"/>
        <source>Robot map</source>
        <translation>ロボット地図</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="200"/>
        <source>Local view</source>
        <translation>ローカルビュー</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="211"/>
        <source>Robot console</source>
        <translation>ロボットコンソール</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="215"/>
        <source>Robots</source>
        <translation>ロボット</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="228"/>
        <source>Telemetry</source>
        <translation>テレメトリ</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="232"/>
        <source>Log</source>
        <translation>ログ</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="290"/>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="291"/>
        <source>&amp;New</source>
        <translation>新規(&amp;N)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="296"/>
        <source>&amp;Open…</source>
        <translation>開く(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="300"/>
        <source>Open project</source>
        <translation>プロジェクトを開く</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="306"/>
        <source>Open &amp;Recent</source>
        <translation>最近使ったファイル(&amp;R)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="314"/>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="316"/>
        <source>Save &amp;As…</source>
        <translation>名前を付けて保存(&amp;A)…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="318"/>
        <source>&amp;Export</source>
        <translation>エクスポート(&amp;E)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="320"/>
        <source>&amp;GeoJSON…</source>
        <translation>&amp;GeoJSON…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="323"/>
        <source>Export GeoJSON</source>
        <translation>GeoJSON をエクスポート</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="324"/>
        <source>GeoJSON (*.geojson);;All files (*)</source>
        <translation>GeoJSON (*.geojson);;すべてのファイル (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="334"/>
        <source>&amp;Print codes…</source>
        <translation>コードを印刷(&amp;P)…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="336"/>
        <source>Plan code p&amp;lacement…</source>
        <translation>コード配置を計画(&amp;L)…</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="339"/>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="342"/>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="343"/>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="345"/>
        <source>&amp;Redo</source>
        <translation>やり直し(&amp;R)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="350"/>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="351"/>
        <source>&amp;Fit maps</source>
        <translation>地図を全体表示(&amp;F)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="352"/>
        <source>&amp;Reset layout</source>
        <translation>レイアウトをリセット(&amp;R)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="368"/>
        <source>&amp;Robot</source>
        <translation>ロボット(&amp;R)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="369"/>
        <source>E-STOP</source>
        <translation>非常停止</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="371"/>
        <source>Emergency stop: the robot stops at once (Esc)</source>
        <translation>非常停止：ロボットを直ちに停止します（Esc）</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="374"/>
        <source>E-STOP: not connected to a robot</source>
        <translation>非常停止：ロボットに接続されていません</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="376"/>
        <source>E-STOP sent</source>
        <translation>非常停止を送信しました</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="380"/>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="381"/>
        <source>&amp;Keyboard shortcuts</source>
        <translation>キーボードショートカット(&amp;K)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="382"/>
        <source>Keyboard shortcuts</source>
        <translation>キーボードショートカット</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="387"/>
        <source>&amp;About Waymark</source>
        <translation>Waymark について(&amp;A)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="388"/>
        <source>About Waymark</source>
        <translation>Waymark について</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="390"/>
        <source>Main</source>
        <translation>メイン</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="417"/>
        <source>Opened %1</source>
        <translation>%1 を開きました</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="429"/>
        <source>Exported %1</source>
        <translation>%1 をエクスポートしました</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="440"/>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="452"/>
        <source>Save project</source>
        <translation>プロジェクトを保存</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="464"/>
        <source>Unsaved changes</source>
        <translation>未保存の変更</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="464"/>
        <source>The project has unsaved changes. Save them?</source>
        <translation>プロジェクトに未保存の変更があります。保存しますか？</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="488"/>
        <source>untitled</source>
        <translation>無題</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="489"/>
        <source>%1[*] — Waymark</source>
        <translation>%1[*] — Waymark</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="529"/>
        <source>Mission: %1 segments, %2 jumps, %3 m</source>
        <translation>ミッション：区間 %1、ジャンプ %2、%3 m</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="555"/>
        <location filename="../app/studio/main_window.cpp" line="579"/>
        <source>Demo: %1</source>
        <translation>デモ：%1</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="561"/>
        <source>Demo: map learned (%1 light records, %2 lights after loop closing). Click in the local view to add waypoints.</source>
        <translation>デモ：地図を学習しました（照明の記録 %1 件、ループ閉合後の照明 %2 個）。ローカルビューをクリックして経由点を追加してください。</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="573"/>
        <source>Demo: explored, %1 junctions. Click a branch in the topological map to send the robot there.</source>
        <translation>デモ：探索完了、分岐点 %1 個。トポロジカルマップの枝をクリックすると、ロボットをそこへ送ります。</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="153"/>
        <location filename="../app/studio/main_window.cpp" line="159"/>
        <location filename="../app/studio/main_window.cpp" line="568"/>
        <source>from the robot</source>
        <translation>ロボットから</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="358"/>
        <source>Follow the &amp;robot in the local view</source>
        <translation>ローカルビューでロボットを追従(&amp;R)</translation>
    </message>
    <message>
        <location filename="../app/studio/main_window.cpp" line="363"/>
        <source>While a mission runs, the local view moves along before the robot leaves it</source>
        <translation>ミッション中、ロボットが出る前にローカルビューが移動します</translation>
    </message>
</context>
<context>
    <name>waymark::studio::MarkerMapDock</name>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="27"/>
        <location filename="../app/studio/marker_map_dock.cpp" line="118"/>
        <source>Marker map</source>
        <translation>マーカーマップ</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="57"/>
        <source>Open &amp;marker map…</source>
        <translation>マーカーマップを開く(&amp;M)…</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="59"/>
        <source>Show a learned marker map (waymark-marker-map JSON)</source>
        <translation>学習済みマーカーマップを表示します（waymark-marker-map JSON）</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="62"/>
        <source>Open marker map</source>
        <translation>マーカーマップを開く</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="63"/>
        <source>Marker maps (*.json);;All files (*)</source>
        <translation>マーカーマップ (*.json);;すべてのファイル (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="84"/>
        <source>Cannot open the marker map: %1</source>
        <translation>マーカーマップを開けません: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="117"/>
        <source>Marker map — %1</source>
        <translation>マーカーマップ — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="100"/>
        <source>Opened marker map %1: %2 global maps, %3 observation points, %4 codes. Click on it to set a destination.</source>
        <translation>マーカーマップ %1 を開きました: グローバルマップ %2 個、観測点 %3 個、コード %4 個。クリックして目的地を設定します。</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="143"/>
        <source>Open a marker map first (File → Open marker map…).</source>
        <translation>先にマーカーマップを開いてください（ファイル → マーカーマップを開く…）。</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="157"/>
        <source>Destination: %1, %2 (map %3)</source>
        <translation>目的地: %1, %2（マップ %3）</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="178"/>
        <source>%1: no path, the observation points there are not linked to the start.</source>
        <translation>%1: 経路がありません。そこの観測点は出発点とつながっていません。</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="191"/>
        <source>from the robot</source>
        <translation>ロボットから</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="191"/>
        <source>from %1</source>
        <translation>%1 から</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="192"/>
        <source>%1, %2 via %3</source>
        <translation>%1、%2、経由: %3</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="199"/>
        <source>No marker map. File → Open marker map… shows one learned in the markers modality.</source>
        <translation>マーカーマップがありません。ファイル → マーカーマップを開く… で、マーカー方式で学習したマップを表示します。</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="207"/>
        <source>&lt;span style=&quot;color:%1&quot;&gt;■&lt;/span&gt; map %2: %3 points, %4 codes</source>
        <translation>&lt;span style=&quot;color:%1&quot;&gt;■&lt;/span&gt; マップ %2: 観測点 %3、コード %4</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="214"/>
        <source>The file holds no global map.</source>
        <translation>このファイルにはグローバルマップがありません。</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="218"/>
        <source>Global maps are drawn side by side, %1 m apart: their frames are unrelated.</source>
        <translation>グローバルマップは %1 m 間隔で横に並べて描かれます。座標系は互いに無関係です。</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="221"/>
        <source>Arrow: a code, pointing where its face looks. Ring: an observation point. Dashed: points that see a common code. Click to set a destination.</source>
        <translation>矢印: コード（印刷面の向き）。円: 観測点。破線: 共通のコードが見える観測点どうし。クリックで目的地を設定します。</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="43"/>
        <source>Send the robot here</source>
        <translation>ロボットをここへ送る</translation>
    </message>
    <message>
        <location filename="../app/studio/marker_map_dock.cpp" line="45"/>
        <source>Upload a mission to the destination clicked on the marker map</source>
        <translation>マーカー地図でクリックした目的地へのミッションをアップロード</translation>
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
        <translation>コードの印刷</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="46"/>
        <source>A01-A40 or A01,A05,B10-B12</source>
        <translation>A01-A40 または A01,A05,B10-B12</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="47"/>
        <source>Labels separated by commas; a range such as A01-A40 keeps the zero padding. Each label once.</source>
        <translation>ラベルはカンマで区切ります。A01-A40 のような範囲は先頭のゼロを保ちます。各ラベルは一度だけです。</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="54"/>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="55"/>
        <source>Side of the printed symbol itself, without its white border (the “size” of the codes in a world file).</source>
        <translation>印刷されるシンボル自体の一辺の長さです。白い余白は含みません（ワールドファイルのコードの「size」）。</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="59"/>
        <source>10 × 10 (up to 3 characters)</source>
        <translation>10 × 10（最大 3 文字）</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="60"/>
        <source>Automatic (smallest that fits each label)</source>
        <translation>自動（各ラベルが収まる最小のサイズ）</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="64"/>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="65"/>
        <source>Letter</source>
        <translation>レター</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="70"/>
        <source>&amp;Labels:</source>
        <translation>ラベル(&amp;L):</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="71"/>
        <source>&amp;Side:</source>
        <translation>一辺(&amp;S):</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="72"/>
        <source>S&amp;ymbol:</source>
        <translation>シンボル(&amp;Y):</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="73"/>
        <source>P&amp;aper:</source>
        <translation>用紙(&amp;A):</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="78"/>
        <source>Print at actual size (100 %), not “fit to page”, so that the codes have exactly this side.</source>
        <translation>コードがちょうどこの大きさになるよう、「用紙に合わせる」ではなく実際のサイズ（100 %）で印刷してください。</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="83"/>
        <source>Pre&amp;view…</source>
        <translation>プレビュー(&amp;V)…</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="84"/>
        <source>&amp;Print…</source>
        <translation>印刷(&amp;P)…</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="135"/>
        <source>Labels: %1</source>
        <translation>ラベル: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="142"/>
        <source>Label %1 does not fit a 10 × 10 code. Use shorter labels (3 characters, a pair of digits counting as one) or the automatic symbol size.</source>
        <translation>ラベル %1 は 10 × 10 のコードに収まりません。短いラベル（3 文字まで。数字 2 桁は 1 文字と数えます）を使うか、シンボルサイズを自動にしてください。</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="160"/>
        <source>Codes: %1 — per page: %2 — pages: %3</source>
        <translation>コード: %1 — 1 ページあたり: %2 — ページ数: %3</translation>
    </message>
    <message>
        <location filename="../app/studio/print_codes_dialog.cpp" line="205"/>
        <source>Printing failed: %1</source>
        <translation>印刷に失敗しました: %1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::ProjectDocument</name>
    <message>
        <location filename="../app/studio/project_document.cpp" line="65"/>
        <source>%1: cannot open: %2</source>
        <translation>%1：開けません：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="78"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="92"/>
        <source>%1: /loop_pairs: %2</source>
        <translation>%1：/loop_pairs：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="102"/>
        <source>%1: /user_map: %2</source>
        <translation>%1：/user_map：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="131"/>
        <source>Nothing to export: learn or open a map first</source>
        <translation>エクスポートするものがありません: まず地図を学習するか開いてください</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="139"/>
        <source>Cannot export: %1</source>
        <translation>エクスポートできません: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="144"/>
        <source>%1: cannot export: %2</source>
        <translation>%1: エクスポートできません: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="168"/>
        <source>%1: cannot save: %2</source>
        <translation>%1：保存できません：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="238"/>
        <source>No map yet: learn one or open a project.</source>
        <translation>地図がありません。学習するかプロジェクトを開いてください。</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="240"/>
        <source>No route.</source>
        <translation>ルートがありません。</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="242"/>
        <source>Route &quot;%1&quot;: click at least two waypoints in the local view.</source>
        <translation>ルート「%1」：ローカルビューで経由点を 2 つ以上クリックしてください。</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="249"/>
        <location filename="../app/studio/project_document.cpp" line="251"/>
        <source>Cannot convert the route: %1</source>
        <translation>ルートを変換できません：%1</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="301"/>
        <source>Route %1</source>
        <translation>ルート %1</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="366"/>
        <source>No robot map.</source>
        <translation>ロボット地図がありません。</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="371"/>
        <source>Pick two different light records.</source>
        <translation>異なる照明の記録を 2 つ選んでください。</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="379"/>
        <source>Close loop %1–%2</source>
        <translation>ループ %1–%2 を閉じる</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="395"/>
        <source>Remove loop pair</source>
        <translation>ループの組を削除</translation>
    </message>
    <message>
        <location filename="../app/studio/project_document.cpp" line="426"/>
        <source>Cannot name %1 “%2”: that is already the label of another node.</source>
        <translation>%1 を「%2」と名付けられません: 別のノードのラベルとして使われています。</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotConsole</name>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="46"/>
        <source>Connection</source>
        <translation>接続</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="55"/>
        <source>none on loopback</source>
        <translation>ループバックでは不要</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="56"/>
        <source>Host</source>
        <translation>ホスト</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="57"/>
        <source>Port</source>
        <translation>ポート</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="58"/>
        <source>Token</source>
        <translation>トークン</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="59"/>
        <source>TLS (pin the robot&apos;s certificate)</source>
        <translation>TLS（ロボットの証明書を固定）</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="61"/>
        <source>Encrypt the connection; the first time, compare the robot&apos;s certificate fingerprint with the one waymarkd logs, then it is remembered</source>
        <translation>接続を暗号化します。初回はロボットの証明書のフィンガープリントを waymarkd のログと比較してください。以後は記憶されます</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="65"/>
        <source>Connect</source>
        <translation>接続</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="66"/>
        <source>Disconnect</source>
        <translation>切断</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="72"/>
        <source>Learning</source>
        <translation>学習</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="74"/>
        <source>Start learning</source>
        <translation>学習を開始</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="75"/>
        <source>Stop and fetch map</source>
        <translation>停止して地図を取得</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="80"/>
        <source>Corridor junctions (topological)</source>
        <translation>通路の分岐点（トポロジカル）</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="81"/>
        <source>The robot chooses its points</source>
        <translation>ロボットが観測点を選ぶ</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="83"/>
        <source>Markers: the robot explores on its own, stops where it reads codes and says when no place is left (learn.start mode auto)</source>
        <translation>コード：ロボットが自ら探索し、コードが読める場所で止まり、残る場所がなくなると知らせます（learn.start mode auto）</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="87"/>
        <location filename="../app/studio/robot_console.cpp" line="103"/>
        <source>crossing label</source>
        <translation>交差点の名前</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="88"/>
        <location filename="../app/studio/robot_console.cpp" line="104"/>
        <source>Mark crossing</source>
        <translation>交差点を記録</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="95"/>
        <source>Teleop: click here, then drive with the arrow keys.</source>
        <translation>遠隔操作：ここをクリックし、矢印キーで操縦します。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="115"/>
        <source>The robot&apos;s exploration report is unreadable: %1</source>
        <translation>ロボットの探索報告を読めません: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="121"/>
        <source>The robot explored on its own: %1 observation points, %2 codes. Stop and fetch the map.</source>
        <translation>ロボットが自ら探索しました：観測点 %1、コード %2。停止して地図を取得してください。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="128"/>
        <source>Mission</source>
        <translation>ミッション</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="130"/>
        <source>Robot is at route start</source>
        <translation>ロボットはルートの始点にいる</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="131"/>
        <source>Tell the robot its pose is the start of the converted mission</source>
        <translation>変換したミッションの始点を現在の姿勢としてロボットに設定します</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="132"/>
        <source>Upload</source>
        <translation>アップロード</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="133"/>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="134"/>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="135"/>
        <source>Resume</source>
        <translation>再開</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="136"/>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="183"/>
        <source>Topological map received.</source>
        <translation>トポロジカルマップを受信しました。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="187"/>
        <source>Robot map received.</source>
        <translation>ロボット地図を受信しました。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="294"/>
        <source>Uploading…</source>
        <translation>アップロード中…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="301"/>
        <source>Upload refused: %1</source>
        <translation>アップロード拒否: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="318"/>
        <source>Mission %1 uploaded; reading it back…</source>
        <translation>ミッション %1 をアップロードしました。読み戻し中…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="330"/>
        <source>the read-back digest is not that of the read-back text</source>
        <translation>読み戻したダイジェストが読み戻したテキストと一致しません</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="332"/>
        <source>the robot stored a different mission than the one sent</source>
        <translation>ロボットは送信したものと異なるミッションを保存しました</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="338"/>
        <source>Mission %1 NOT verified: %2</source>
        <translation>ミッション %1 は検証されていません: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="344"/>
        <source>✔ Mission %1 verified: the robot holds what was sent</source>
        <translation>✔ ミッション %1 を検証しました: ロボットは送信内容を保持しています</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="349"/>
        <source>Mission %1 verified but not started: %2</source>
        <translation>ミッション %1 は検証済みですが開始されていません：%2</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="352"/>
        <source>Mission %1 verified and started.</source>
        <translation>ミッション %1 を検証して開始しました。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="355"/>
        <source>Mission %1 uploaded and verified; press Start.</source>
        <translation>ミッション %1 をアップロードし検証しました。開始を押してください。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="444"/>
        <source>Unknown robot</source>
        <translation>不明なロボット</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="445"/>
        <source>The robot %1 is not in your list of known robots.</source>
        <translation>ロボット %1 は既知のロボットの一覧にありません。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="449"/>
        <source>Its certificate&apos;s SHA-256 fingerprint is
%1

Compare it with the one the robot shows (waymarkd logs it when it starts). Trust this robot and remember it?</source>
        <translation>証明書の SHA-256 フィンガープリントは
%1

ロボットが示すもの（waymarkd が起動時にログに出します）と比較してください。このロボットを信頼して記憶しますか？</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="78"/>
        <source>Ceiling lights</source>
        <translation>天井照明</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="79"/>
        <source>DataMatrix codes</source>
        <translation>DataMatrix コード</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="102"/>
        <source>observation point (empty: automatic)</source>
        <translation>観測点（空欄：自動）</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="104"/>
        <source>Mark observation point</source>
        <translation>観測点を記録</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="176"/>
        <source>Marker map received.</source>
        <translation>マーカー地図を受信しました。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="200"/>
        <source>Head sweep at the observation point…</source>
        <translation>観測点で頭部を旋回中…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_console.cpp" line="203"/>
        <source>Observation point %1 mapped: %2 codes.</source>
        <translation>観測点 %1 を地図化：コード %2 個。</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotLink</name>
    <message>
        <location filename="../app/link/robot_link.cpp" line="79"/>
        <source>robot refused hello: %1</source>
        <translation>ロボットが hello を拒否しました：%1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="87"/>
        <source>bad hello reply: %1</source>
        <translation>hello の応答が不正です：%1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="39"/>
        <source>connection closed by the robot</source>
        <translation>ロボットが接続を閉じました</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="52"/>
        <source>TLS handshake failed (%1): is the robot serving TLS? A plain robot is reached with the TLS box unticked</source>
        <translation>TLS ハンドシェイクに失敗しました（%1）。ロボットは TLS を提供していますか？ TLS なしのロボットには TLS のチェックを外して接続します</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="132"/>
        <source>the robot %1 sent no certificate</source>
        <translation>ロボット %1 は証明書を送りませんでした</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="143"/>
        <source>cannot read the known robots: %1</source>
        <translation>既知のロボットを読めません: %1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="153"/>
        <source>the certificate of %1 has CHANGED: %2 trusts SHA-256 %3, the robot now shows %4. Someone may be impersonating the robot; if it was given a new certificate, remove its line from that file.</source>
        <translation>%1 の証明書が変わりました: %2 が信頼する SHA-256 は %3 ですが、ロボットは現在 %4 を示しています。誰かがロボットになりすましている可能性があります。新しい証明書を与えた場合は、そのファイルから該当行を削除してください。</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="164"/>
        <source>the robot %1 was not trusted (certificate SHA-256 %2)</source>
        <translation>ロボット %1 は信頼されませんでした（証明書 SHA-256 %2）</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="172"/>
        <source>trusted for this session, but not remembered: %1</source>
        <translation>このセッションでは信頼しましたが、記憶できませんでした: %1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="192"/>
        <location filename="../app/link/robot_link.cpp" line="200"/>
        <source>disconnected</source>
        <translation>切断されました</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="238"/>
        <source>unreadable data from the robot: %1</source>
        <translation>ロボットから読めないデータ：%1</translation>
    </message>
    <message>
        <location filename="../app/link/robot_link.cpp" line="247"/>
        <source>robot error: %1</source>
        <translation>ロボットのエラー：%1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotMapDock</name>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="22"/>
        <source>Robot map</source>
        <translation>ロボット地図</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="33"/>
        <source>Pick loop pair…</source>
        <translation>ループの組を選ぶ…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="34"/>
        <source>Click two records of one physical light in the robot map</source>
        <translation>ロボット地図で同じ照明の記録を 2 つクリックしてください</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="37"/>
        <source>Remove pair</source>
        <translation>組を削除</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="112"/>
        <source>Route health: at most %1 m without a mapped light (limit %2 m)</source>
        <translation>経路の健全性: 地図上の照明なしの区間は最大 %1 m(上限 %2 m)</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="121"/>
        <source>⚠ segment %1 (step %2): %3 m without a mapped light (limit %4 m), %5 lights passed</source>
        <translation>⚠ 区間 %1(ステップ %2): 地図上の照明なしで %3 m(上限 %4 m)、通過する照明 %5 個</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="135"/>
        <source>Click the first record of the light in the robot map.</source>
        <translation>ロボット地図で照明の 1 つ目の記録をクリックしてください。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="143"/>
        <source>No light record there; click closer to a light.</source>
        <translation>そこには照明の記録がありません。照明の近くをクリックしてください。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="148"/>
        <source>First record %1; now click the other record of the same light.</source>
        <translation>1 つ目の記録は %1 です。同じ照明のもう一方の記録をクリックしてください。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="155"/>
        <source>Loop %1–%2 closed; user map recomputed.</source>
        <translation>ループ %1–%2 を閉じ、ユーザー地図を再計算しました。</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_map_dock.cpp" line="157"/>
        <source>Cannot close the loop %1–%2: %3</source>
        <translation>ループ %1–%2 を閉じられません：%3</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotStatusBar</name>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="17"/>
        <location filename="../app/studio/robot_status_bar.cpp" line="32"/>
        <source>Disconnected</source>
        <translation>未接続</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="18"/>
        <source>Robot: —</source>
        <translation>ロボット：—</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="21"/>
        <location filename="../app/studio/robot_status_bar.cpp" line="57"/>
        <source>Mission %p%</source>
        <translation>ミッション %p%</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="35"/>
        <source>Connecting…</source>
        <translation>接続中…</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="39"/>
        <source>Connected to %1</source>
        <translation>%1 に接続済み</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="40"/>
        <source>Connected to %1 over TLS</source>
        <translation>%1 に TLS で接続しました</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="43"/>
        <source>Plain TCP: not encrypted</source>
        <translation>平文の TCP：暗号化されていません</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="44"/>
        <source>Certificate SHA-256 %1</source>
        <translation>証明書 SHA-256 %1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="53"/>
        <source>Robot: %1</source>
        <translation>ロボット：%1</translation>
    </message>
    <message>
        <location filename="../app/studio/robot_status_bar.cpp" line="65"/>
        <source>Learning %p%</source>
        <translation>学習 %p%</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RobotsDock</name>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="29"/>
        <source>name</source>
        <translation>名前</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="32"/>
        <source>host:port, e.g. 127.0.0.1:7600</source>
        <translation>ホスト:ポート（例 127.0.0.1:7600）</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="36"/>
        <source>token (not saved)</source>
        <translation>トークン（保存されません）</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="37"/>
        <source>The robot&apos;s token, when it requires one: kept until the studio closes, never written to the project</source>
        <translation>ロボットが必要とする場合のトークン：スタジオを閉じるまで保持され、プロジェクトには書き込まれません</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="39"/>
        <source>Add</source>
        <translation>追加</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="41"/>
        <source>Remove</source>
        <translation>削除</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="43"/>
        <source>Drive this robot</source>
        <translation>このロボットを操作</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="45"/>
        <source>Connect the robot console to the selected robot as its controller: missions go to it</source>
        <translation>ロボットコンソールを選択したロボットにコントローラとして接続します：ミッションはそのロボットに送られます</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Robot</source>
        <translation>ロボット</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Address</source>
        <translation>アドレス</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Link</source>
        <translation>接続</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>State</source>
        <translation>状態</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="50"/>
        <source>Mission</source>
        <translation>ミッション</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="135"/>
        <source>Give a name and HOST:PORT</source>
        <translation>名前と ホスト:ポート を入力してください</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="140"/>
        <source>A robot of this name is listed already</source>
        <translation>この名前のロボットはすでに一覧にあります</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="175"/>
        <source>connected</source>
        <translation>接続済み</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="176"/>
        <location filename="../app/studio/robots_dock.cpp" line="228"/>
        <source>connecting</source>
        <translation>接続中</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="235"/>
        <source>no map</source>
        <translation>地図なし</translation>
    </message>
    <message>
        <location filename="../app/studio/robots_dock.cpp" line="237"/>
        <source>another map</source>
        <translation>別の地図</translation>
    </message>
</context>
<context>
    <name>waymark::studio::RouteDock</name>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="18"/>
        <source>Route</source>
        <translation>ルート</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="30"/>
        <source>route name</source>
        <translation>ルート名</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="31"/>
        <source>New route</source>
        <translation>新しいルート</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="32"/>
        <source>Up</source>
        <translation>上へ</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="33"/>
        <source>Down</source>
        <translation>下へ</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="34"/>
        <source>Delete</source>
        <translation>削除</translation>
    </message>
    <message>
        <location filename="../app/studio/route_dock.cpp" line="38"/>
        <source>Route %1</source>
        <translation>ルート %1</translation>
    </message>
</context>
<context>
    <name>waymark::studio::TopoMapDock</name>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="28"/>
        <location filename="../app/studio/topo_map_dock.cpp" line="213"/>
        <source>Topological map</source>
        <translation>トポロジカルマップ</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="40"/>
        <source>Open…</source>
        <translation>開く…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="41"/>
        <source>Save map…</source>
        <translation>マップを保存…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="43"/>
        <source>Write the map with its node names (waymark-topo-map JSON)</source>
        <translation>ノード名付きでマップを書き出します（waymark-topo-map JSON）</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="44"/>
        <source>Send the robot here</source>
        <translation>ロボットをここへ送る</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="47"/>
        <source>Upload a topological mission to the place clicked on a branch</source>
        <translation>枝でクリックした場所へのトポロジカルミッションをアップロード</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="59"/>
        <source>&lt;b&gt;Belief&lt;/b&gt; (localisation, one bar per state)</source>
        <translation>&lt;b&gt;信念&lt;/b&gt;（自己位置推定、状態ごとに1本のバー）</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="65"/>
        <source>Open &amp;topological map…</source>
        <translation>トポロジカルマップを開く(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="67"/>
        <source>Show a learned topological map (waymark-topo-map JSON)</source>
        <translation>学習済みトポロジカルマップを表示します（waymark-topo-map JSON）</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="70"/>
        <source>Open topological map</source>
        <translation>トポロジカルマップを開く</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="71"/>
        <location filename="../app/studio/topo_map_dock.cpp" line="83"/>
        <source>Topological maps (*.json);;All files (*)</source>
        <translation>トポロジカルマップ (*.json);;すべてのファイル (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="75"/>
        <source>&amp;Topological map…</source>
        <translation>トポロジカルマップ(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="77"/>
        <source>Save the topological map with its node names</source>
        <translation>ノード名付きでトポロジカルマップを保存</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="82"/>
        <source>Save topological map</source>
        <translation>トポロジカルマップを保存</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="137"/>
        <source>Cannot open the topological map: %1</source>
        <translation>トポロジカルマップを開けません: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="152"/>
        <source>Cannot save the topological map: %1</source>
        <translation>トポロジカルマップを保存できません: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="157"/>
        <source>Saved the topological map to %1</source>
        <translation>トポロジカルマップを %1 に保存しました</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="165"/>
        <source>Opened topological map %1: %2 nodes, %3 branches, %4 unexplored. Click a branch to set a destination, double-click a node to name it.</source>
        <translation>トポロジカルマップ %1 を開きました: ノード %2、枝 %3、未探索 %4。枝をクリックすると目的地を設定し、ノードをダブルクリックすると名前を付けます。</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="195"/>
        <source>No topological map. File → Open topological map… shows one learned in the topo modality.</source>
        <translation>トポロジカルマップがありません。ファイル → トポロジカルマップを開く… で topo モダリティで学習したマップを表示します。</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="200"/>
        <source>%1 nodes, %2 branches, %3 unexplored stubs</source>
        <translation>ノード %1、枝 %2、未探索の枝先 %3</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="205"/>
        <source>Disc: a junction, one spoke per outlet; Yk: its corridor type arriving eastward (+x). Dashed “?”: unexplored. Arrow: the robot. Click a branch to set a destination; double-click a node to name it.</source>
        <translation>円: 分岐点（出口ごとに1本の線）。Yk: 東向き（+x）に到着したときの通路タイプ。破線の「?」: 未探索。矢印: ロボット。枝をクリックすると目的地を設定し、ノードをダブルクリックすると名前を付けます。</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="256"/>
        <source>Destination: %1 m from %2 toward %3. “Send the robot here” uploads it.</source>
        <translation>目的地: %2 から %3 方向へ %1 m。「ロボットをここへ送る」でアップロードします。</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="265"/>
        <source>Name node</source>
        <translation>ノードに名前を付ける</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="266"/>
        <source>Name of %1 (empty: %2):</source>
        <translation>%1 の名前（空欄: %2）:</translation>
    </message>
    <message>
        <location filename="../app/studio/topo_map_dock.cpp" line="218"/>
        <source>Topological map — %1</source>
        <translation>トポロジカルマップ — %1</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::LocalViewWidget</name>
    <message>
        <location filename="../widgets/local_view_widget.cpp" line="161"/>
        <source>%1 (record %2)</source>
        <translation>%1（記録 %2）</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::MarkerMapScene</name>
    <message>
        <location filename="../widgets/marker_map_scene.cpp" line="363"/>
        <source>map %1</source>
        <translation>マップ %1</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::MissionStepsModel</name>
    <message>
        <location filename="../widgets/route_models.cpp" line="137"/>
        <source>segment</source>
        <translation>区間</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="152"/>
        <source>jump</source>
        <translation>ジャンプ</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="158"/>
        <source>rotation %1°</source>
        <translation>回転 %1°</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="169"/>
        <source>#</source>
        <translation>番号</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="171"/>
        <source>Step</source>
        <translation>ステップ</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="173"/>
        <source>From</source>
        <translation>始点</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="175"/>
        <source>To</source>
        <translation>終点</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="177"/>
        <source>Landmarks</source>
        <translation>ランドマーク</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::RouteTableModel</name>
    <message>
        <location filename="../widgets/route_models.cpp" line="52"/>
        <source>(any)</source>
        <translation>（任意）</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="69"/>
        <source>#</source>
        <translation>番号</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="71"/>
        <source>Light</source>
        <translation>照明</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="73"/>
        <source>Instance</source>
        <translation>記録</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="75"/>
        <source>Offset x (m)</source>
        <translation>オフセット x (m)</translation>
    </message>
    <message>
        <location filename="../widgets/route_models.cpp" line="77"/>
        <source>Offset y (m)</source>
        <translation>オフセット y (m)</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::TelemetryPlot</name>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="29"/>
        <source>robot time (s)</source>
        <translation>ロボット時刻 (s)</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="30"/>
        <source>m, m/s</source>
        <translation>m、m/s</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="32"/>
        <location filename="../widgets/telemetry_plot.cpp" line="40"/>
        <source>corrections</source>
        <translation>補正</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="34"/>
        <source>pose error (m)</source>
        <translation>姿勢誤差 (m)</translation>
    </message>
    <message>
        <location filename="../widgets/telemetry_plot.cpp" line="37"/>
        <source>speed (m/s)</source>
        <translation>速度 (m/s)</translation>
    </message>
</context>
<context>
    <name>waymark::widgets::TopoBeliefBars</name>
    <message>
        <location filename="../widgets/topo_belief_bars.cpp" line="51"/>
        <source>No belief: the robot is not localising.</source>
        <translation>信念なし: ロボットは自己位置推定をしていません。</translation>
    </message>
    <message>
        <location filename="../widgets/topo_belief_bars.cpp" line="82"/>
        <source>and %1 more states</source>
        <translation>ほか %1 状態</translation>
    </message>
</context>
</TS>
