#include "markers/code_visibility.hpp"

namespace waymark {

CodeVisibility visibilityForCodeSize(double size_m) {
    CodeVisibility v;
    v.range_m = 2.5 * size_m / 0.08;
    v.min_range_m = 0.3 * size_m / 0.08;
    return v;
}

} // namespace waymark
