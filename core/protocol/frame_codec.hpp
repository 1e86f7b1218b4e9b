#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace waymark::protocol {

// Frame layout (DESIGN.md §4): a 4-byte unsigned big-endian length N, then N bytes of UTF-8
// JSON. 1 <= N <= kMaxFramePayload.
inline constexpr std::size_t kFrameHeaderSize = 4;
inline constexpr std::size_t kMaxFramePayload = 16u * 1024u * 1024u;

// Returns `json` framed for the wire. Throws std::length_error when it is empty or longer than
// kMaxFramePayload. The caller provides UTF-8 (nlohmann's dump() does).
std::string encodeFrame(const std::string& json);

// Returns whether `bytes` is well-formed UTF-8 (no overlong forms, no surrogates, <= U+10FFFF).
// When it is not and `badOffset` is given, stores the offset of the first bad byte there.
bool isValidUtf8(std::string_view bytes, std::size_t* badOffset = nullptr);

// Why a byte stream stopped being readable; `code` is one of the error codes of messages.hpp
// ("frame-too-large" or "bad-frame").
struct FrameError {
    std::string code;
    std::string message;
};

// Cuts a byte stream into frame payloads. Feed it whatever the socket delivered, then call
// next() until it returns nothing. An error is sticky: once error() is set, next() returns
// nothing and feed() discards its input (the connection is to be closed).
class FrameDecoder {
  public:
    // Appends `n` bytes from `data`. Bytes already consumed are dropped lazily, so that
    // partial feeds cost amortized O(n).
    void feed(const char* data, std::size_t n);
    void feed(std::string_view bytes) { feed(bytes.data(), bytes.size()); }

    // Returns the payload of the next complete frame, or nothing when none is complete yet or
    // the stream is in error. A payload that is not UTF-8 sets the error instead.
    std::optional<std::string> next();

    // Returns the stream's error, if any.
    const std::optional<FrameError>& error() const { return error_; }

    // Returns the number of received bytes not yet returned as frames.
    std::size_t buffered() const { return buffer_.size() - read_; }

  private:
    // Checks the header at read_ once it is complete; sets error_ on a bad length.
    void checkHeader();

    std::string buffer_;
    std::size_t read_ = 0;               // bytes of buffer_ already consumed
    std::optional<std::size_t> pending_; // validated length of the frame at read_
    std::optional<FrameError> error_;
};

} // namespace waymark::protocol
