#pragma once

namespace waymark::studio {

// Runs the studio: parses `waymark [--demo] [--speed X] [--lang xx] [PROJECT.waymark]`, installs
// the translations (--lang, else the system locale), shows the main window. Returns the exit
// status (2 for bad usage).
int runStudio(int argc, char** argv);

} // namespace waymark::studio
