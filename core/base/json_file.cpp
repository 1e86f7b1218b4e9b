#include "base/json_file.hpp"

#include "base/input_error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace waymark {

namespace fs = std::filesystem;

namespace {

// Returns nlohmann's explanation without its "[json.exception...] parse error at line L,
// column C: " prefix: we report the position ourselves, in the common "file: L:C:" form.
std::string shortParseMessage(const std::string& what) {
    const auto at = what.find("parse error");
    if (at != std::string::npos) {
        const auto colon = what.find(": ", at);
        if (colon != std::string::npos)
            return what.substr(colon + 2);
    }
    return what;
}

// Converts the byte count nlohmann gives (position of the last character read, 1-based) into
// a 1-based line and column. nlohmann reads a whole token before judging it, so the column is
// that of the offending token's last character (the closing quote of an unexpected string).
void lineAndColumn(const std::string& text, std::size_t byte, int& line, int& column) {
    std::size_t index = byte == 0 ? 0 : byte - 1;
    if (index > text.size())
        index = text.size();
    line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < index; ++i) {
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    }
    column = static_cast<int>(index - lineStart) + 1;
}

template <class Json> Json parseText(const std::string& text, const std::string& source) {
    Json j;
    try {
        j = Json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        int line = 0, column = 0;
        lineAndColumn(text, e.byte, line, column);
        throw InputError(source, "", shortParseMessage(e.what()), line, column);
    } catch (const nlohmann::json::out_of_range& e) {
        // A number beyond double's range ("1e999"): nlohmann gives the token, not its place.
        const std::string what = e.what();
        const auto quote = what.find('\'');
        int line = 0, column = 0;
        if (quote != std::string::npos) {
            const auto token = what.substr(quote + 1, what.size() - quote - 2);
            const auto at = text.find(token);
            if (at != std::string::npos)
                lineAndColumn(text, at + token.size(), line, column);
        }
        const auto bracket = what.find("] ");
        throw InputError(source, "", bracket == std::string::npos ? what : what.substr(bracket + 2),
                         line, column);
    }
    if (!j.is_object())
        throw InputError(source, "",
                         std::string("expected a JSON object at the top level, got ") +
                             j.type_name());
    return j;
}

std::string readText(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw InputError(path, "", "cannot open file: it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, "", std::string("cannot open file: ") + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad())
        throw InputError(path, "", std::string("cannot read file: ") + std::strerror(errno));
    return buffer.str();
}

template <class Json>
void checkFormatImpl(const Json& j, const std::string& source, const std::string& format,
                     int supportedMajorVersion, const std::string& prefix) {
    if (!j.is_object())
        throw InputError(source, prefix, std::string("expected an object, got ") + j.type_name());
    const auto f = j.find("format");
    if (f == j.end())
        throw InputError(source, prefix + "/format", "missing required field");
    if (!f->is_string())
        throw InputError(source, prefix + "/format",
                         std::string("expected a string, got ") + f->type_name());
    if (f->template get<std::string>() != format)
        throw InputError(source, prefix + "/format",
                         "expected \"" + format + "\", got " + f->dump());
    const auto v = j.find("version");
    if (v == j.end())
        throw InputError(source, prefix + "/version", "missing required field");
    if (!v->is_number_integer())
        throw InputError(source, prefix + "/version",
                         "expected an integer, got " +
                             (v->is_number() ? v->dump() : std::string(v->type_name())));
    if (*v != supportedMajorVersion)
        throw InputError(source, prefix + "/version",
                         "unsupported version " + v->dump() + " (this reader supports version " +
                             std::to_string(supportedMajorVersion) + ")");
}

// Failure message of a system call, for std::runtime_error.
std::string systemError(const std::string& path, const std::string& what, int err) {
    return "cannot write " + path + ": " + what + ": " + std::strerror(err);
}

} // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
    return parseText<nlohmann::json>(text, source);
}

nlohmann::ordered_json parseOrderedJsonText(const std::string& text, const std::string& source) {
    return parseText<nlohmann::ordered_json>(text, source);
}

nlohmann::json readJsonFile(const std::string& path) {
    return parseText<nlohmann::json>(readText(path), path);
}

nlohmann::ordered_json readOrderedJsonFile(const std::string& path) {
    return parseText<nlohmann::ordered_json>(readText(path), path);
}

void writeFileAtomic(const std::string& path, const std::string& content) {
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // The temporary must live in the target's directory: rename() is only atomic within one
    // file system. The name is unique per process and call, so concurrent writers never clash.
    static std::atomic<unsigned> counter{0};
    int fd = -1;
    std::string temp;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        temp = (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                       "-" + std::to_string(counter++)))
                   .string();
        fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            throw std::runtime_error(
                systemError(path, "cannot create temporary file in " + dir.string(), errno));
    }
    if (fd < 0)
        throw std::runtime_error(systemError(path, "cannot create temporary file", EEXIST));

    const auto fail = [&](const std::string& what) {
        const int err = errno;
        if (fd >= 0)
            ::close(fd);
        ::unlink(temp.c_str());
        throw std::runtime_error(systemError(path, what, err));
    };

    // Keep the permissions of a file we replace; a new file gets 0666 minus the umask.
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode))
        ::fchmod(fd, existing.st_mode & 07777);

    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fail("cannot write temporary file");
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    // Without fsync a crash after rename() could leave an empty file under the final name.
    if (::fsync(fd) != 0)
        fail("cannot flush temporary file");
    if (::close(fd) != 0) {
        fd = -1;
        fail("cannot close temporary file");
    }
    fd = -1;
    if (::rename(temp.c_str(), path.c_str()) != 0)
        fail("cannot rename temporary file");
}

void writeJsonFileAtomic(const std::string& path, const nlohmann::json& j) {
    writeFileAtomic(path, j.dump(2) + "\n");
}

void writeJsonFileAtomic(const std::string& path, const nlohmann::ordered_json& j) {
    writeFileAtomic(path, j.dump(2) + "\n");
}

void checkFormat(const nlohmann::json& j, const std::string& source, const std::string& format,
                 int supportedMajorVersion, const std::string& pointerPrefix) {
    checkFormatImpl(j, source, format, supportedMajorVersion, pointerPrefix);
}

void checkFormat(const nlohmann::ordered_json& j, const std::string& source,
                 const std::string& format, int supportedMajorVersion,
                 const std::string& pointerPrefix) {
    checkFormatImpl(j, source, format, supportedMajorVersion, pointerPrefix);
}

} // namespace waymark
