#include "robot_access.hpp"

#include "base/input_error.hpp"
#include "protocol/known_robots.hpp"

#include <cctype>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace waymark::cli {

RobotAccess robotAccess(const Args& args, const std::string& address, Io io) {
    RobotAccess a;
    a.address = address;
    a.tls.enabled = args.options.count("--tls") > 0;
    if (const auto f = args.get("--fingerprint")) {
        try {
            a.tls.fingerprint = protocol::normalizeFingerprint(*f);
        } catch (const InputError& e) {
            throw UsageError("--fingerprint: " + e.problem());
        }
        a.tls.enabled = true;
    }
    const bool acceptNew = args.options.count("--accept-new") > 0;
    if (!a.tls.enabled && (acceptNew || args.get("--known-robots")))
        throw UsageError("--accept-new and --known-robots need --tls");
    if (const auto list = args.get("--known-robots"))
        a.tls.knownRobots = *list;
    if (acceptNew) {
        a.tls.trustNew = [err = &io.err](const std::string& robot, const std::string& fp) {
            *err << "trusting the new robot " << robot << ", certificate SHA-256 " << fp << '\n';
            return true;
        };
    } else if (::isatty(STDIN_FILENO)) {
        // Like ssh: a person at a terminal compares the fingerprint and answers.
        a.tls.trustNew = [err = &io.err](const std::string& robot, const std::string& fp) {
            *err << "The robot " << robot << " is not known. Its certificate has SHA-256\n  " << fp
                 << "\nTrust it and remember it? [y/N] " << std::flush;
            std::string answer;
            std::getline(std::cin, answer);
            return answer == "y" || answer == "Y" || answer == "yes";
        };
    }
    if (const auto f = args.get("--token-file")) {
        std::ifstream in(*f);
        if (!in)
            throw std::runtime_error("--token-file: cannot read " + *f);
        std::ostringstream s;
        s << in.rdbuf();
        std::string token = s.str();
        while (!token.empty() && std::isspace(static_cast<unsigned char>(token.back())))
            token.pop_back();
        if (token.empty())
            throw std::runtime_error("--token-file: " + *f + " is empty");
        a.token = token;
    }
    return a;
}

} // namespace waymark::cli
