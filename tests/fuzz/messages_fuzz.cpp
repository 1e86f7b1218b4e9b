// The message parsers on one frame payload: a client's request (what the daemon reads) and a
// robot's reply or event (what the studio and waymark-cli read). Neither may throw; a request
// that parses must serialize to text that parses to the same request.
#include "fuzz_support.hpp"
#include "protocol/messages.hpp"

using namespace waymark::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string payload = waymark::fuzz::text(data, size);

    const RequestParse parsed = parseRequest(payload);
    if (const auto* request = std::get_if<Request>(&parsed)) {
        const std::string written = serializeRequest(*request);
        const RequestParse again = parseRequest(written);
        const auto* back = std::get_if<Request>(&again);
        if (!back)
            waymark::fuzz::fail("a serialized request is refused: " + written);
        if (serializeRequest(*back) != written)
            waymark::fuzz::fail("a request does not survive serializing: " + written);
        if (const auto* upload = std::get_if<MissionUpload>(&request->body))
            (void)verifyMissionUpload(*upload);
    } else {
        const auto& error = std::get<ProtocolError>(parsed);
        (void)makeError(error);
    }

    const ServerMessageParse message = parseServerMessage(payload);
    if (const auto* event = std::get_if<Event>(&message))
        (void)serializeEvent(*event);
    return 0;
}
