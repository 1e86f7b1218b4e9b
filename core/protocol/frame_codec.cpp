#include "protocol/frame_codec.hpp"

#include "protocol/error_codes.hpp"

#include <stdexcept>

namespace waymark::protocol {

std::string encodeFrame(const std::string& json) {
    if (json.empty())
        throw std::length_error("encodeFrame: empty payload");
    if (json.size() > kMaxFramePayload)
        throw std::length_error("encodeFrame: payload of " + std::to_string(json.size()) +
                                " bytes exceeds " + std::to_string(kMaxFramePayload));
    const auto n = static_cast<std::uint32_t>(json.size());
    std::string out;
    out.reserve(kFrameHeaderSize + json.size());
    out += static_cast<char>((n >> 24) & 0xff);
    out += static_cast<char>((n >> 16) & 0xff);
    out += static_cast<char>((n >> 8) & 0xff);
    out += static_cast<char>(n & 0xff);
    out += json;
    return out;
}

bool isValidUtf8(std::string_view bytes, std::size_t* badOffset) {
    const auto* s = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t n = bytes.size();
    std::size_t i = 0;
    const auto bad = [&](std::size_t at) {
        if (badOffset)
            *badOffset = at;
        return false;
    };
    while (i < n) {
        const unsigned char c = s[i];
        if (c < 0x80) {
            ++i;
            continue;
        }
        // Lead byte: sequence length and the allowed range of the second byte (which is what
        // excludes overlong forms, surrogates and code points above U+10FFFF).
        std::size_t len = 0;
        unsigned char lo = 0x80, hi = 0xbf;
        if (c >= 0xc2 && c <= 0xdf) {
            len = 2;
        } else if (c >= 0xe0 && c <= 0xef) {
            len = 3;
            if (c == 0xe0)
                lo = 0xa0;
            else if (c == 0xed)
                hi = 0x9f;
        } else if (c >= 0xf0 && c <= 0xf4) {
            len = 4;
            if (c == 0xf0)
                lo = 0x90;
            else if (c == 0xf4)
                hi = 0x8f;
        } else {
            return bad(i);
        }
        if (i + len > n)
            return bad(i);
        if (s[i + 1] < lo || s[i + 1] > hi)
            return bad(i);
        for (std::size_t k = 2; k < len; ++k)
            if ((s[i + k] & 0xc0) != 0x80)
                return bad(i);
        i += len;
    }
    return true;
}

void FrameDecoder::feed(const char* data, std::size_t n) {
    if (error_ || n == 0)
        return;
    // Drop consumed bytes once they are at least half the buffer: each byte is moved at most
    // about once, and the buffer never holds more than twice the unconsumed data.
    if (read_ > 0 && read_ * 2 >= buffer_.size()) {
        buffer_.erase(0, read_);
        read_ = 0;
    }
    buffer_.append(data, n);
    checkHeader();
}

void FrameDecoder::checkHeader() {
    if (error_ || pending_ || buffered() < kFrameHeaderSize)
        return;
    const auto* h = reinterpret_cast<const unsigned char*>(buffer_.data() + read_);
    const std::size_t length = (std::size_t{h[0]} << 24) | (std::size_t{h[1]} << 16) |
                               (std::size_t{h[2]} << 8) | std::size_t{h[3]};
    if (length == 0) {
        error_ = FrameError{std::string(errc::kBadFrame), "frame of length 0"};
    } else if (length > kMaxFramePayload) {
        error_ = FrameError{std::string(errc::kFrameTooLarge),
                            "frame length " + std::to_string(length) + " exceeds the limit of " +
                                std::to_string(kMaxFramePayload) +
                                " bytes (is the peer speaking the Waymark protocol?)"};
    } else {
        pending_ = length;
        return;
    }
    // Nothing more will be read: free the memory now.
    buffer_.clear();
    buffer_.shrink_to_fit();
    read_ = 0;
}

std::optional<std::string> FrameDecoder::next() {
    checkHeader();
    if (error_ || !pending_ || buffered() < kFrameHeaderSize + *pending_)
        return std::nullopt;
    const std::size_t length = *pending_;
    const std::string_view payload(buffer_.data() + read_ + kFrameHeaderSize, length);
    std::size_t badAt = 0;
    if (!isValidUtf8(payload, &badAt)) {
        error_ = FrameError{std::string(errc::kBadFrame),
                            "frame payload is not valid UTF-8 (byte " + std::to_string(badAt) +
                                " of " + std::to_string(length) + ")"};
        buffer_.clear();
        buffer_.shrink_to_fit();
        read_ = 0;
        pending_.reset();
        return std::nullopt;
    }
    std::string out(payload);
    read_ += kFrameHeaderSize + length;
    pending_.reset();
    if (read_ == buffer_.size()) {
        buffer_.clear(); // keeps the capacity for the next frames
        read_ = 0;
    }
    checkHeader();
    return out;
}

} // namespace waymark::protocol
