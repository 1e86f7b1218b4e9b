// waymark: the operator studio (DESIGN.md §5). The logic lives in waymark_studio_lib.
#include "studio_app.hpp"

int main(int argc, char** argv) {
    return waymark::studio::runStudio(argc, argv);
}
