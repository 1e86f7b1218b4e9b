// The frame decoder on a byte stream cut into arbitrary chunks: the first input byte seeds the
// chunk sizes. Whatever the cuts, the frames and the error must be those of the whole stream fed
// at once, every frame must be UTF-8 within the size limit, and the encoder must give its bytes
// back.
#include "fuzz_support.hpp"
#include "protocol/frame_codec.hpp"

#include <vector>

using waymark::protocol::FrameDecoder;

namespace {

struct Decoded {
    std::vector<std::string> frames;
    std::optional<std::string> error;
};

// Drains every complete frame from `d` into `out`.
void drain(FrameDecoder& d, Decoded& out) {
    while (auto f = d.next())
        out.frames.push_back(std::move(*f));
    if (d.error())
        out.error = d.error()->code;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    const std::string stream = waymark::fuzz::text(data + 1, size - 1);

    Decoded whole;
    FrameDecoder one;
    one.feed(stream);
    drain(one, whole);

    Decoded cut;
    FrameDecoder many;
    std::uint32_t state = data[0] * 2654435761u + 1;
    for (std::size_t at = 0; at < stream.size();) {
        state = state * 1664525u + 1013904223u;
        const std::size_t n = std::min<std::size_t>(1 + (state >> 24) % 17, stream.size() - at);
        many.feed(stream.data() + at, n);
        drain(many, cut);
        at += n;
    }
    if (cut.frames != whole.frames || cut.error != whole.error)
        waymark::fuzz::fail("chunked decoding differs from decoding the whole stream");

    for (const auto& f : whole.frames) {
        if (f.empty() || f.size() > waymark::protocol::kMaxFramePayload ||
            !waymark::protocol::isValidUtf8(f))
            waymark::fuzz::fail("a returned frame breaks the frame rules");
        FrameDecoder back;
        back.feed(waymark::protocol::encodeFrame(f));
        const auto again = back.next();
        if (!again || *again != f || back.buffered() != 0)
            waymark::fuzz::fail("encodeFrame and the decoder disagree");
    }
    return 0;
}
