// waymark-cli: every pipeline step headless (DESIGN.md §5).
#include "cli_app.hpp"

#include <iostream>

int main(int argc, char** argv) {
    return waymark::cli::runCli({argv + 1, argv + argc}, {std::cout, std::cerr});
}
