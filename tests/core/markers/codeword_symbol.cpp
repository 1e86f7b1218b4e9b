#include "codeword_symbol.hpp"

#include <array>
#include <stdexcept>

namespace waymark::testing {
namespace {

// GF(256) with the Data Matrix polynomial x^8 + x^5 + x^3 + x^2 + 1 (301).
int gfMul(int a, int b) {
    int r = 0;
    while (b) {
        if (b & 1)
            r ^= a;
        a <<= 1;
        if (a & 0x100)
            a ^= 301;
        b >>= 1;
    }
    return r;
}

// Error codewords: the remainder of data(x) x^n over the generator (x + a^1)...(x + a^n).
std::vector<std::uint8_t> errorCodewords(const std::vector<std::uint8_t>& data, int n) {
    std::vector<int> g{1}; // highest degree first
    int alpha = 1;
    for (int i = 1; i <= n; ++i) {
        alpha = gfMul(alpha, 2);
        std::vector<int> next(g.size() + 1, 0);
        for (size_t k = 0; k < g.size(); ++k) {
            next[k] ^= g[k];
            next[k + 1] ^= gfMul(g[k], alpha);
        }
        g = next;
    }
    std::vector<int> ecc(size_t(n), 0);
    for (const int d : data) {
        const int m = d ^ ecc[0];
        for (int i = 0; i + 1 < n; ++i)
            ecc[size_t(i)] = ecc[size_t(i + 1)] ^ gfMul(m, g[size_t(i + 1)]);
        ecc[size_t(n - 1)] = gfMul(m, g[size_t(n)]);
    }
    return {ecc.begin(), ecc.end()};
}

// Annex F: which codeword bit every module of the mapping matrix holds.
class Placement {
  public:
    Placement(int nrow, int ncol) : nrow_(nrow), ncol_(ncol), cell_(size_t(nrow * ncol), 0) {}

    // Returns, per module (row-major), 10 * codeword (1-based) + bit (1 = most significant),
    // or 1 for the fixed dark corner modules, 0 for light ones.
    std::vector<int> run() {
        int chr = 1, row = 4, col = 0;
        do {
            if (row == nrow_ && col == 0)
                corner({{nrow_ - 1, 0},
                        {nrow_ - 1, 1},
                        {nrow_ - 1, 2},
                        {0, ncol_ - 2},
                        {0, ncol_ - 1},
                        {1, ncol_ - 1},
                        {2, ncol_ - 1},
                        {3, ncol_ - 1}},
                       chr++);
            if (row == nrow_ - 2 && col == 0 && ncol_ % 4)
                corner({{nrow_ - 3, 0},
                        {nrow_ - 2, 0},
                        {nrow_ - 1, 0},
                        {0, ncol_ - 4},
                        {0, ncol_ - 3},
                        {0, ncol_ - 2},
                        {0, ncol_ - 1},
                        {1, ncol_ - 1}},
                       chr++);
            if (row == nrow_ - 2 && col == 0 && ncol_ % 8 == 4)
                corner({{nrow_ - 3, 0},
                        {nrow_ - 2, 0},
                        {nrow_ - 1, 0},
                        {0, ncol_ - 2},
                        {0, ncol_ - 1},
                        {1, ncol_ - 1},
                        {2, ncol_ - 1},
                        {3, ncol_ - 1}},
                       chr++);
            if (row == nrow_ + 4 && col == 2 && !(ncol_ % 8))
                corner({{nrow_ - 1, 0},
                        {nrow_ - 1, ncol_ - 1},
                        {0, ncol_ - 3},
                        {0, ncol_ - 2},
                        {0, ncol_ - 1},
                        {1, ncol_ - 3},
                        {1, ncol_ - 2},
                        {1, ncol_ - 1}},
                       chr++);
            do { // up and to the right
                if (row < nrow_ && col >= 0 && !at(row, col))
                    utah(row, col, chr++);
                row -= 2;
                col += 2;
            } while (row >= 0 && col < ncol_);
            row += 1;
            col += 3;
            do { // down and to the left
                if (row >= 0 && col < ncol_ && !at(row, col))
                    utah(row, col, chr++);
                row += 2;
                col -= 2;
            } while (row < nrow_ && col >= 0);
            row += 3;
            col += 1;
        } while (row < nrow_ || col < ncol_);
        if (!at(nrow_ - 1, ncol_ - 1))
            at(nrow_ - 1, ncol_ - 1) = at(nrow_ - 2, ncol_ - 2) = 1;
        return cell_;
    }

  private:
    int& at(int r, int c) { return cell_[size_t(r * ncol_ + c)]; }
    void module(int row, int col, int chr, int bit) {
        if (row < 0) {
            row += nrow_;
            col += 4 - ((nrow_ + 4) % 8);
        }
        if (col < 0) {
            col += ncol_;
            row += 4 - ((ncol_ + 4) % 8);
        }
        at(row, col) = 10 * chr + bit;
    }
    void utah(int row, int col, int chr) {
        const int d[8][2] = {{-2, -2}, {-2, -1}, {-1, -2}, {-1, -1},
                             {-1, 0},  {0, -2},  {0, -1},  {0, 0}};
        for (int b = 0; b < 8; ++b)
            module(row + d[b][0], col + d[b][1], chr, b + 1);
    }
    void corner(const int (&cells)[8][2], int chr) {
        for (int b = 0; b < 8; ++b)
            module(cells[b][0], cells[b][1], chr, b + 1);
    }
    int nrow_, ncol_;
    std::vector<int> cell_;
};

} // namespace

CodeModules symbolFromCodewords(const std::vector<std::uint8_t>& data, int size) {
    // Square single-region sizes: data and error codewords (ISO/IEC 16022 Table 7).
    static const std::array<std::array<int, 3>, 9> table{{{10, 3, 5},
                                                          {12, 5, 7},
                                                          {14, 8, 10},
                                                          {16, 12, 12},
                                                          {18, 18, 14},
                                                          {20, 22, 18},
                                                          {22, 30, 20},
                                                          {24, 36, 24},
                                                          {26, 44, 28}}};
    int dataWords = 0, errorWords = 0;
    for (const auto& t : table)
        if (t[0] == size)
            dataWords = t[1], errorWords = t[2];
    if (dataWords == 0)
        throw std::invalid_argument("symbolFromCodewords: size " + std::to_string(size) +
                                    " is not a single-region square symbol");
    if (int(data.size()) > dataWords)
        throw std::invalid_argument("symbolFromCodewords: " + std::to_string(data.size()) +
                                    " codewords do not fit " + std::to_string(dataWords));
    std::vector<std::uint8_t> words = data;
    while (int(words.size()) < dataWords) {
        const int position = int(words.size()) + 1;
        int pad = 129;
        if (words.size() > data.size()) { // pads after the first are randomised (253-state)
            pad = 129 + (149 * position) % 253 + 1;
            if (pad > 254)
                pad -= 254;
        }
        words.push_back(std::uint8_t(pad));
    }
    const auto ecc = errorCodewords(words, errorWords);
    words.insert(words.end(), ecc.begin(), ecc.end());

    const int n = size - 2; // the mapping matrix: the symbol without its finder pattern
    const std::vector<int> cells = Placement(n, n).run();
    CodeModules m;
    m.rows = m.cols = size;
    m.dark.assign(size_t(size * size), 0);
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
            bool dark;
            if (c == 0 || r == size - 1)
                dark = true; // solid finder bars: left column, bottom row
            else if (r == 0)
                dark = c % 2 == 0; // alternating top row
            else if (c == size - 1)
                dark = (size - 1 - r) % 2 == 0; // alternating right column
            else {
                const int v = cells[size_t((r - 1) * n + (c - 1))];
                if (v < 10)
                    dark = v == 1;
                else
                    dark = (words[size_t(v / 10 - 1)] >> (8 - v % 10)) & 1;
            }
            m.dark[size_t(r * size + c)] = dark ? 1 : 0;
        }
    return m;
}

} // namespace waymark::testing
