#include "markers/code_text.hpp"

#include <iconv.h>

#include <array>

namespace waymark {
namespace {

// ASCII-mode codewords with a meaning of their own (ISO/IEC 16022 Table 2).
constexpr int kPad = 129, kC40 = 230, kBase256 = 231, kFnc1 = 232, kStructuredAppend = 233,
              kReaderProgramming = 234, kUpperShift = 235, kMacro05 = 236, kMacro06 = 237,
              kX12 = 238, kText = 239, kEdifact = 240, kEci = 241, kUnlatch = 254;
constexpr char kGs = 0x1D, kRs = 0x1E, kEot = 0x04;

// Bytes in one character set, as decoded so far.
struct Segment {
    int eci = -1; // -1: the default (ISO 8859-1)
    std::string bytes;
};

class Decoder {
  public:
    explicit Decoder(const std::vector<std::uint8_t>& data) : cw_(data) {}

    CodeText run() {
        CodeText out;
        segments_.push_back({});
        bool macro = false;
        if (!cw_.empty() && (cw_[0] == kMacro05 || cw_[0] == kMacro06)) {
            push("[)>");
            push(kRs);
            push(cw_[0] == kMacro05 ? "05" : "06");
            push(kGs);
            macro = true;
            pos_ = 1;
        }
        while (pos_ < cw_.size() && error_.empty() && !ended_)
            ascii(out);
        if (macro && error_.empty()) {
            push(kRs);
            push(kEot);
        }
        if (!error_.empty()) {
            out.error = error_;
            return out;
        }
        for (const auto& s : segments_)
            if (s.eci >= 0 && out.eci < 0)
                out.eci = s.eci;
        if (out.eci < 0) {
            out.text = segments_.front().bytes;
            return out;
        }
        for (const auto& s : segments_) {
            const auto utf8 = toUtf8(s);
            if (!utf8) {
                out.error =
                    "ECI " + std::to_string(s.eci) + ": the text is not in its character set";
                return out;
            }
            out.text += *utf8;
        }
        return out;
    }

  private:
    void push(char c) { segments_.back().bytes.push_back(c); }
    void push(const char* s) { segments_.back().bytes.append(s); }
    void fail(std::string why) {
        if (error_.empty())
            error_ = std::move(why);
    }

    // One ASCII-mode codeword (and the scheme it latches to, if any).
    void ascii(CodeText& out) {
        const size_t at = pos_;
        const int c = cw_[pos_++];
        if (c >= 1 && c <= 128) {
            push(char(c - 1 + (upper_ ? 128 : 0)));
            upper_ = false;
            return;
        }
        if (upper_ && c != kUpperShift) {
            // Upper shift applies to the next ASCII value only.
            fail("upper shift before codeword " + std::to_string(c));
            return;
        }
        if (c == kPad) {
            ended_ = true; // the rest is padding
            return;
        }
        if (c >= 130 && c <= 229) {
            const int d = c - 130;
            push(char('0' + d / 10));
            push(char('0' + d % 10));
            return;
        }
        switch (c) {
        case kC40:
        case kText:
            return c40Text(c == kText);
        case kX12:
            return x12();
        case kEdifact:
            return edifact();
        case kBase256:
            return base256();
        case kFnc1:
            if (at == 0 || (at == 1 && (cw_[0] == kMacro05 || cw_[0] == kMacro06)))
                out.gs1 = true; // flags GS1 data; not part of the text
            else
                push(kGs);
            return;
        case kUpperShift:
            if (upper_)
                fail("two upper shifts in a row");
            upper_ = true;
            return;
        case kStructuredAppend:
            // Symbol sequence and a two-codeword file id follow; they are not text.
            out.structured = true;
            if (pos_ + 3 > cw_.size())
                fail("structured append header cut short");
            pos_ += 3;
            return;
        case kReaderProgramming:
            return; // only meaningful to a reader's set-up; carries no text
        case kMacro05:
        case kMacro06:
            if (at != 0)
                fail("macro codeword " + std::to_string(c) + " not in first position");
            return;
        case kEci:
            return eci();
        default:
            fail("codeword " + std::to_string(c) + " is not valid in ASCII encodation");
        }
    }

    // ECI designator (§5.4.1): one to three codewords after 241.
    void eci() {
        auto next = [&]() -> int {
            if (pos_ >= cw_.size()) {
                fail("ECI designator cut short");
                return 1;
            }
            return cw_[pos_++];
        };
        const int c1 = next();
        int value = 0;
        if (c1 >= 1 && c1 <= 127)
            value = c1 - 1;
        else if (c1 >= 128 && c1 <= 191)
            value = (c1 - 128) * 254 + (next() - 1) + 127;
        else if (c1 >= 192 && c1 <= 253) {
            const int c2 = next(), c3 = next();
            value = (c1 - 192) * 64516 + (c2 - 1) * 254 + (c3 - 1) + 16383;
        } else
            fail("invalid ECI designator " + std::to_string(c1));
        if (!eciCharset(value))
            fail("ECI " + std::to_string(value) + " names no character set this reader knows");
        segments_.push_back({value, {}});
    }

    // The next three C40/Text/X12 values, packed in a pair of codewords as 1600 a + 40 b + c + 1.
    // False at an unlatch (consumed), at the end, or with one codeword left (ASCII follows
    // without an unlatch).
    bool nextTriple(std::array<int, 3>& values) {
        if (pos_ >= cw_.size() || !error_.empty())
            return false;
        if (cw_[pos_] == kUnlatch) {
            ++pos_;
            return false;
        }
        if (pos_ + 1 >= cw_.size())
            return false;
        const int v = cw_[pos_] * 256 + cw_[pos_ + 1] - 1;
        pos_ += 2;
        values = {v / 1600, (v / 40) % 40, v % 40};
        return true;
    }

    // C40 and Text (§5.2.5, §5.2.6): three values in each pair of codewords.
    void c40Text(bool text) {
        int shift = 0; // 0 basic set, 1..3 shift sets
        std::array<int, 3> values{};
        while (nextTriple(values)) {
            for (const int value : values) {
                int ch = -1;
                if (shift == 0) {
                    if (value <= 2)
                        shift = value + 1;
                    else if (value == 3)
                        ch = ' ';
                    else if (value <= 13)
                        ch = '0' + value - 4;
                    else
                        ch = (text ? 'a' : 'A') + value - 14;
                } else if (shift == 1) {
                    ch = value; // control characters 0-31
                    shift = 0;
                } else if (shift == 2) {
                    if (value <= 14)
                        ch = value + 33;
                    else if (value <= 21)
                        ch = value + 43;
                    else if (value <= 26)
                        ch = value + 69;
                    else if (value == 27)
                        ch = kGs; // FNC1
                    else if (value == 30)
                        upperText_ = true;
                    else
                        fail("C40/Text shift 2 value " + std::to_string(value));
                    shift = 0;
                } else {
                    if (!text)
                        ch = value + 96;
                    else if (value == 0)
                        ch = '`';
                    else if (value <= 26)
                        ch = 'A' + value - 1;
                    else
                        ch = value - 27 + '{';
                    shift = 0;
                }
                if (ch >= 0) {
                    push(char(ch + (upperText_ ? 128 : 0)));
                    upperText_ = false;
                }
            }
        }
    }

    // ANSI X12 (§5.2.7): CR * > space 0-9 A-Z, three to a pair of codewords.
    void x12() {
        std::array<int, 3> values{};
        while (nextTriple(values)) {
            for (const int value : values) {
                static constexpr std::array<char, 4> special{'\r', '*', '>', ' '};
                if (value <= 3)
                    push(special[size_t(value)]);
                else if (value <= 13)
                    push(char('0' + value - 4));
                else if (value <= 39)
                    push(char('A' + value - 14));
                else
                    fail("X12 value " + std::to_string(value));
            }
        }
    }

    // EDIFACT (§5.2.8): four 6-bit values in three codewords; 011111 returns to ASCII at the
    // next codeword boundary.
    void edifact() {
        while (pos_ + 2 < cw_.size() && error_.empty()) {
            const std::uint32_t bits = (std::uint32_t(cw_[pos_]) << 16) |
                                       (std::uint32_t(cw_[pos_ + 1]) << 8) | cw_[pos_ + 2];
            for (int i = 0; i < 4; ++i) {
                const int value = int((bits >> (18 - 6 * i)) & 0x3F);
                if (value == 0x1F) {
                    pos_ += size_t(std::min(3, i + 1)); // the codewords this value touched
                    return;
                }
                push(char(value < 32 ? value | 0x40 : value));
            }
            pos_ += 3;
        }
        // Fewer than three codewords left: ASCII without an unlatch.
    }

    // Base 256 (§5.2.9): a length field, then bytes, all under the 255-state randomiser.
    void base256() {
        auto unrandom = [&](size_t index) { // index: the codeword's 1-based position
            const int r = int((149 * index) % 255) + 1;
            const int v = cw_[index - 1] - r;
            return v < 0 ? v + 256 : v;
        };
        if (pos_ >= cw_.size())
            return fail("Base 256 field without a length");
        const int d0 = unrandom(++pos_);
        size_t length = 0;
        if (d0 == 0)
            length = cw_.size() - pos_;
        else if (d0 <= 249)
            length = size_t(d0);
        else {
            if (pos_ >= cw_.size())
                return fail("Base 256 length cut short");
            length = size_t(d0 - 249) * 250 + size_t(unrandom(++pos_));
        }
        if (pos_ + length > cw_.size())
            return fail("Base 256 field runs past the data");
        for (size_t i = 0; i < length; ++i)
            push(char(unrandom(++pos_)));
    }

    static std::optional<std::string> toUtf8(const Segment& s) {
        const std::string charset = s.eci < 0 ? "ISO-8859-1" : *eciCharset(s.eci);
        if (charset == "UTF-8")
            return s.bytes;
        iconv_t cd = iconv_open("UTF-8", charset.c_str());
        if (cd == iconv_t(-1))
            return std::nullopt;
        std::string out(s.bytes.size() * 4 + 4, '\0');
        char* in = const_cast<char*>(s.bytes.data());
        size_t inLeft = s.bytes.size();
        char* dst = out.data();
        size_t outLeft = out.size();
        const size_t r = iconv(cd, &in, &inLeft, &dst, &outLeft);
        iconv_close(cd);
        if (r == size_t(-1))
            return std::nullopt;
        out.resize(out.size() - outLeft);
        return out;
    }

    const std::vector<std::uint8_t>& cw_;
    size_t pos_ = 0;
    bool upper_ = false, upperText_ = false, ended_ = false;
    std::vector<Segment> segments_;
    std::string error_;
};

} // namespace

std::optional<std::string> eciCharset(int eci) {
    // AIM ITS/04-023 character-set ECIs, as glibc's iconv names them.
    switch (eci) {
    case 0:
    case 2:
        return "CP437";
    case 1:
    case 3:
        return "ISO-8859-1";
    case 20:
        return "SHIFT_JIS";
    case 21:
        return "CP1250";
    case 22:
        return "CP1251";
    case 23:
        return "CP1252";
    case 24:
        return "CP1256";
    case 25:
        return "UTF-16BE";
    case 26:
        return "UTF-8";
    case 27:
        return "ASCII";
    case 28:
        return "BIG5";
    case 29:
        return "GB2312";
    case 30:
        return "EUC-KR";
    case 32:
        return "GB18030";
    case 33:
        return "UTF-16LE";
    case 34:
        return "UTF-32BE";
    case 35:
        return "UTF-32LE";
    default:
        break;
    }
    if (eci >= 4 && eci <= 13) // ISO 8859-2 ... 8859-11
        return "ISO-8859-" + std::to_string(eci - 2);
    if (eci >= 15 && eci <= 18) // ISO 8859-13 ... 8859-16 (there is no 8859-12)
        return "ISO-8859-" + std::to_string(eci - 2);
    return std::nullopt;
}

CodeText decodeCodeText(const std::vector<std::uint8_t>& data) {
    return Decoder(data).run();
}

} // namespace waymark
