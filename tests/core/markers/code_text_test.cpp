// Data codewords to text (core/markers/code_text): hand-worked streams of ISO/IEC 16022's
// encodation schemes and ECIs, and libdmtx's own encoder in every scheme read back.
#include "codeword_symbol.hpp"
#include "markers/code_detector.hpp"
#include "markers/code_text.hpp"
#include "markers/dmtx_session.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

namespace {
CodeText text(std::vector<std::uint8_t> cw) {
    return decodeCodeText(cw);
}
} // namespace

TEST(CodeText, AsciiCharactersDigitPairsAndPads) {
    // 'A' is 65 + 1; "05" is the digit pair 130 + 5; 129 starts the padding.
    const CodeText t = text({66, 135, 129, 25, 175});
    EXPECT_EQ(t.error, "");
    EXPECT_EQ(t.text, "A05");
    EXPECT_EQ(t.eci, -1);
}

TEST(CodeText, AnEciConvertsTheTextAfterItFromItsCharacterSet) {
    // Zxing's ECI sample: "¶" as ISO 8859-1 0xB6 (upper shift 235, then 0xB6 - 128 + 1 = 55),
    // ECI 7 (241, 7 + 1): ISO 8859-5, in which the same byte 0xB6 is "Ж" (U+0416). libdmtx
    // gives 0xB6 0x07 0xB6: the designator as a control byte and the wrong letter.
    const CodeText t = text({235, 55, 241, 8, 235, 55, 129});
    EXPECT_EQ(t.error, "");
    EXPECT_EQ(t.eci, 7);
    EXPECT_EQ(t.text, "\xC2\xB6\xD0\x96"); // UTF-8 of U+00B6 U+0416
}

TEST(CodeText, TwoAndThreeCodewordEciDesignators) {
    // 128..191 then one more: (c1 - 128) * 254 + (c2 - 1) + 127. ECI 899 is not a character set.
    const CodeText big = text({241, 131, 11, 66});
    EXPECT_EQ(big.text, "");
    EXPECT_EQ(big.error, "ECI 899 names no character set this reader knows");
    // UTF-8 (ECI 26) keeps the bytes as they are.
    const CodeText utf8 = text({241, 27, 235, 0xD0 - 127, 235, 0x96 - 127});
    EXPECT_EQ(utf8.error, "");
    EXPECT_EQ(utf8.eci, 26);
    EXPECT_EQ(utf8.text, "\xD0\x96");
    EXPECT_NE(text({241}).error, "");
}

TEST(CodeText, C40X12EdifactAndBase256) {
    // C40 "AIM" (ISO/IEC 16022's example): 1600*14 + 40*22 + 26 + 1 = 23307 = 91*256 + 11.
    EXPECT_EQ(text({230, 91, 11, 254, 129}).text, "AIM");
    // Text is C40 with the cases swapped.
    EXPECT_EQ(text({239, 91, 11, 254, 129}).text, "aim");
    // X12 "ABC": 1600*14 + 40*15 + 16 + 1 = 23017 = 89*256 + 233.
    EXPECT_EQ(text({238, 89, 233, 254, 129}).text, "ABC");
    // EDIFACT "AB", then unlatch (011111): 000001 000010 011111 000000 = 0x04 0x27 0xC0.
    EXPECT_EQ(text({240, 4, 39, 192, 66}).text, "ABA");
    // Base 256 "ab" under the 255-state randomiser, R(n) = 149n mod 255 + 1: length 2 at n=2
    // (2 + 44), 'a' at n=3 (97 + 193 - 256), 'b' at n=4 (98 + 87).
    EXPECT_EQ(text({231, 46, 34, 185}).text, "ab");
    EXPECT_EQ(text({231, 47, 34, 185}).error, "Base 256 field runs past the data");
}

TEST(CodeText, Fnc1MacrosAndInvalidCodewords) {
    const CodeText gs1 = text({232, 66, 232, 67});
    EXPECT_TRUE(gs1.gs1);
    EXPECT_EQ(gs1.text, "A\x1D"
                        "B");
    EXPECT_EQ(text({237, 66}).text, "[)>\x1E"
                                    "06\x1D"
                                    "A\x1E\x04");
    EXPECT_EQ(text({66, 250}).error, "codeword 250 is not valid in ASCII encodation");
    EXPECT_EQ(text({0}).error, "codeword 0 is not valid in ASCII encodation");
    const CodeText appended = text({233, 1, 2, 3, 66});
    EXPECT_TRUE(appended.structured);
    EXPECT_EQ(appended.text, "A");
}

namespace {

// Encodes `label` with libdmtx in `scheme`, decodes the printed symbol with libdmtx and returns
// what messageText makes of its codewords, and libdmtx's own text (empty: no read).
std::pair<CodeText, std::string> throughLibdmtx(const std::string& label, int scheme) {
    DmtxEncode* enc = dmtxEncodeCreate();
    dmtxEncodeSetProp(enc, DmtxPropScheme, scheme);
    dmtxEncodeSetProp(enc, DmtxPropModuleSize, 4);
    dmtxEncodeSetProp(enc, DmtxPropMarginSize, 8);
    dmtxEncodeSetProp(enc, DmtxPropPixelPacking, DmtxPack8bppK);
    std::vector<unsigned char> bytes(label.begin(), label.end());
    std::pair<CodeText, std::string> out;
    if (dmtxEncodeDataMatrix(enc, int(bytes.size()), bytes.data()) == DmtxPass) {
        DmtxSession s;
        s.image =
            dmtxImageCreate(enc->image->pxl, enc->image->width, enc->image->height, DmtxPack8bppK);
        s.decode = dmtxDecodeCreate(s.image, 1);
        RegionGuard reg{dmtxRegionFindNext(s.decode, nullptr)};
        if (reg.region) {
            MessageGuard msg{dmtxDecodeMatrixRegion(s.decode, reg.region, DmtxUndefined)};
            if (msg.message) {
                out.first = messageText(*msg.message, reg.region->sizeIdx);
                out.second.assign(reinterpret_cast<const char*>(msg.message->output),
                                  size_t(msg.message->outputIdx));
            }
        }
    }
    dmtxEncodeDestroy(&enc);
    return out;
}

} // namespace

TEST(CodeText, LibdmtxsEncoderInEverySchemeReadsBackTheSame) {
    // Property: random labels from each scheme's alphabet, encoded by libdmtx, decode to the
    // label.
    std::mt19937 rng(7);
    const std::pair<int, std::string> schemes[] = {
        {DmtxSchemeAscii, "AZaz09 -./:"},   {DmtxSchemeC40, "ABCXYZ0123 "},
        {DmtxSchemeText, "abcxyz0123 "},    {DmtxSchemeX12, "ABZ09*> \r"},
        {DmtxSchemeEdifact, "ABZ09 -./:@"}, {DmtxSchemeBase256, "Aa0 \x01\x7f\xb6\xff"}};
    int checked = 0;
    for (const auto& [scheme, alphabet] : schemes)
        for (int k = 0; k < 15; ++k) {
            std::string label;
            const int n = 1 + int(rng() % 20);
            for (int i = 0; i < n; ++i)
                label.push_back(alphabet[rng() % alphabet.size()]);
            const auto [ours, theirs] = throughLibdmtx(label, scheme);
            if (theirs.empty())
                continue; // libdmtx refused this label in this scheme
            EXPECT_EQ(ours.error, "") << "scheme " << scheme << " '" << label << "'";
            // Not compared with `theirs`: libdmtx 0.7 misreads some one- and two-character
            // C40/Text symbols of its own ("A" as "N5", "b" as "o").
            EXPECT_EQ(ours.text, label) << "scheme " << scheme;
            ++checked;
        }
    EXPECT_GE(checked, 60);
}

TEST(CodeText, TheTestsCodewordSymbolsAreLibdmtxsOwn) {
    // The hand-built symbols below are sound: for ASCII "A05" (66, 135) they equal libdmtx's,
    // module for module, at two sizes.
    for (const int size : {10, 14}) {
        const CodeModules ours = waymark::testing::symbolFromCodewords({66, 135}, size);
        const CodeModules theirs = encodeDataMatrix("A05", size);
        ASSERT_EQ(ours.rows, theirs.rows);
        EXPECT_EQ(ours.dark, theirs.dark) << size << "x" << size;
    }
}

TEST(CodeText, AnEciSymbolReadsAsItsTextAndSaysWhichEci) {
    // "¶Ж" as zxing's ECI sample holds it: ISO 8859-1 0xB6, ECI 7, 0xB6 again. Today's libdmtx
    // labels read it as 0xB6 0x07 0xB6 (a control byte and the wrong letter); the detector
    // must give the UTF-8 text and ECI 7.
    const CodeModules m = waymark::testing::symbolFromCodewords({235, 55, 241, 8, 235, 55}, 14);
    const cv::Mat symbol = renderCodeModules(m, 8, 3);
    cv::Mat image(240, 320, CV_8UC1, cv::Scalar(200));
    symbol.copyTo(image(cv::Rect(90, 50, symbol.cols, symbol.rows)));
    const CodeDetectionResult r = detectCodes(image);
    ASSERT_EQ(r.codes.size(), 1u);
    EXPECT_EQ(r.codes[0].label, "\xC2\xB6\xD0\x96");
    EXPECT_EQ(r.codes[0].eci, 7);
    EXPECT_EQ(r.unconfirmed, 0);
}
