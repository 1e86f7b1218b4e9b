#include "protocol/error_codes.hpp"
#include "protocol/frame_codec.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace waymark::protocol {
namespace {

// The 4-byte big-endian header of a frame of `n` bytes.
std::string header(std::uint32_t n) {
    return {static_cast<char>(n >> 24), static_cast<char>((n >> 16) & 0xff),
            static_cast<char>((n >> 8) & 0xff), static_cast<char>(n & 0xff)};
}

std::vector<std::string> drain(FrameDecoder& d) {
    std::vector<std::string> out;
    while (auto f = d.next())
        out.push_back(*f);
    return out;
}

TEST(FrameCodecTest, EncodesBigEndianLengthThenPayload) {
    const std::string frame = encodeFrame(R"({"a":1})");
    ASSERT_EQ(frame.size(), 11u);
    EXPECT_EQ(frame.substr(0, 4), std::string("\x00\x00\x00\x07", 4));
    EXPECT_EQ(frame.substr(4), R"({"a":1})");
    // 300 bytes: 0x0000012c.
    EXPECT_EQ(encodeFrame(std::string(300, 'x')).substr(0, 4), std::string("\x00\x00\x01\x2c", 4));
}

TEST(FrameCodecTest, EncodeRefusesEmptyAndOversizePayloads) {
    EXPECT_THROW(encodeFrame(""), std::length_error);
    EXPECT_THROW(encodeFrame(std::string(kMaxFramePayload + 1, ' ')), std::length_error);
}

TEST(FrameCodecTest, RoundTripsOneFrame) {
    FrameDecoder d;
    const std::string payload = R"({"type":"status","id":1,"note":"\u00e9 é 日本"})";
    d.feed(encodeFrame(payload));
    const auto f = d.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(*f, payload);
    EXPECT_FALSE(d.next());
    EXPECT_FALSE(d.error());
    EXPECT_EQ(d.buffered(), 0u);
}

TEST(FrameCodecTest, SplitFeedsByteByByte) {
    const std::vector<std::string> payloads = {R"({"id":1})", R"({"id":2,"x":"ab"})", "{}"};
    std::string stream;
    for (const auto& p : payloads)
        stream += encodeFrame(p);
    FrameDecoder d;
    std::vector<std::string> got;
    for (const char c : stream) {
        d.feed(&c, 1);
        for (auto& f : drain(d))
            got.push_back(f);
    }
    EXPECT_EQ(got, payloads);
    EXPECT_FALSE(d.error());
    EXPECT_EQ(d.buffered(), 0u);
}

TEST(FrameCodecTest, SeveralFramesInOneFeedAndATailForLater) {
    std::string stream;
    for (int i = 0; i < 5; ++i)
        stream += encodeFrame("{\"id\":" + std::to_string(i) + "}");
    const std::string last = encodeFrame(R"({"id":99})");
    stream += last.substr(0, 6);
    FrameDecoder d;
    d.feed(stream);
    const auto got = drain(d);
    ASSERT_EQ(got.size(), 5u);
    EXPECT_EQ(got[3], R"({"id":3})");
    EXPECT_EQ(d.buffered(), 6u);
    d.feed(last.substr(6));
    const auto rest = drain(d);
    ASSERT_EQ(rest.size(), 1u);
    EXPECT_EQ(rest[0], R"({"id":99})");
}

TEST(FrameCodecTest, ManySmallFeedsStayLinear) {
    // 20000 frames fed in 7-byte pieces: a quadratic buffer would take seconds here.
    std::string stream;
    for (int i = 0; i < 20000; ++i)
        stream += encodeFrame("{\"id\":" + std::to_string(i) + "}");
    FrameDecoder d;
    std::size_t frames = 0;
    for (std::size_t at = 0; at < stream.size(); at += 7) {
        d.feed(stream.data() + at, std::min<std::size_t>(7, stream.size() - at));
        frames += drain(d).size();
    }
    EXPECT_EQ(frames, 20000u);
    EXPECT_FALSE(d.error());
}

TEST(FrameCodecTest, LengthZeroIsABadFrame) {
    FrameDecoder d;
    d.feed(header(0) + encodeFrame("{}"));
    EXPECT_FALSE(d.next());
    ASSERT_TRUE(d.error());
    EXPECT_EQ(d.error()->code, errc::kBadFrame);
    EXPECT_EQ(d.error()->message, "frame of length 0");
}

TEST(FrameCodecTest, OversizeLengthIsRejectedFromTheHeaderAlone) {
    FrameDecoder d;
    d.feed(header(kMaxFramePayload + 1));
    ASSERT_TRUE(d.error()); // no need to wait for 16 MiB of payload
    EXPECT_EQ(d.error()->code, errc::kFrameTooLarge);
    EXPECT_EQ(d.error()->message, "frame length 16777217 exceeds the limit of 16777216 bytes (is "
                                  "the peer speaking the Waymark protocol?)");
    EXPECT_FALSE(d.next());
}

TEST(FrameCodecTest, ExactlyTheLimitIsAccepted) {
    // A JSON string filling exactly 16 MiB, fed in 1 MiB pieces.
    std::string payload(kMaxFramePayload, 'a');
    payload.front() = '"';
    payload.back() = '"';
    const std::string frame = encodeFrame(payload);
    FrameDecoder d;
    const std::size_t piece = 1u << 20;
    for (std::size_t at = 0; at < frame.size(); at += piece) {
        d.feed(frame.data() + at, std::min(piece, frame.size() - at));
        if (at + piece < frame.size()) {
            EXPECT_FALSE(d.next());
        }
    }
    const auto f = d.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->size(), kMaxFramePayload);
    EXPECT_FALSE(d.error());
}

TEST(FrameCodecTest, InvalidUtf8IsABadFrame) {
    FrameDecoder d;
    d.feed(encodeFrame(R"({"id":1})") + encodeFrame("{\"a\":\"\xff\"}") + encodeFrame("{}"));
    const auto first = d.next();
    ASSERT_TRUE(first);
    EXPECT_EQ(*first, R"({"id":1})");
    EXPECT_FALSE(d.next());
    ASSERT_TRUE(d.error());
    EXPECT_EQ(d.error()->code, errc::kBadFrame);
    EXPECT_EQ(d.error()->message, "frame payload is not valid UTF-8 (byte 6 of 9)");
    // Sticky: nothing more, even for good frames fed later.
    d.feed(encodeFrame("{}"));
    EXPECT_FALSE(d.next());
    EXPECT_EQ(d.buffered(), 0u);
}

TEST(FrameCodecTest, GarbageBytesAreRejected) {
    FrameDecoder d;
    d.feed(std::string("GET / HTTP/1.1\r\n"));
    ASSERT_TRUE(d.error());
    EXPECT_EQ(d.error()->code, errc::kFrameTooLarge); // "GET " is 1195725856
    EXPECT_FALSE(d.next());
}

TEST(FrameCodecTest, Utf8Validation) {
    struct Case {
        std::string bytes;
        bool valid;
        std::size_t badAt;
    };
    const std::vector<Case> cases = {
        {"plain ascii", true, 0},
        {"\xc3\xa9", true, 0},          // é
        {"\xe6\x97\xa5", true, 0},      // 日
        {"\xf0\x9f\x98\x80", true, 0},  // U+1F600
        {"\xf4\x8f\xbf\xbf", true, 0},  // U+10FFFF
        {"a\x80", false, 1},            // lone continuation byte
        {"\xc0\xaf", false, 0},         // overlong '/'
        {"\xe0\x80\xaf", false, 0},     // overlong
        {"\xed\xa0\x80", false, 0},     // surrogate U+D800
        {"\xf4\x90\x80\x80", false, 0}, // above U+10FFFF
        {"ab\xe6\x97", false, 2},       // truncated
        {"\xc3(", false, 0},            // bad continuation
        {"\xf5\x80\x80\x80", false, 0}, // invalid lead byte
    };
    for (const auto& c : cases) {
        std::size_t at = 12345;
        EXPECT_EQ(isValidUtf8(c.bytes, &at), c.valid) << testing::PrintToString(c.bytes);
        if (!c.valid) {
            EXPECT_EQ(at, c.badAt) << testing::PrintToString(c.bytes);
        }
    }
}

} // namespace
} // namespace waymark::protocol
