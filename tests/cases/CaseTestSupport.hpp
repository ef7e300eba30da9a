#pragma once
// Runs the `freerun` executable like a user would and reads back what it wrote.

#include "solver/io/Csv.hpp"
#include "solver/io/Json.hpp"

#include "../TestFiles.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace freerun::testing {

struct CommandResult {
    int exitCode = -1;
    std::string output; ///< stdout and stderr together
};

inline CommandResult runFreerun(const std::string& args) {
    const std::string cmd = std::string(FREERUN_EXE) + " " + args + " 2>&1";
    CommandResult r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
    const int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline io::Json readJson(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return io::Json::parse(ss.str());
}

inline std::string caseDeck(const std::string& name) {
    return std::string(FREERUN_SOURCE_DIR) + "/cases/" + name + "/case.yaml";
}

} // namespace freerun::testing
