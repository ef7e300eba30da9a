#include "AtomicFile.hpp"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace freerun::io {

void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path&)>& write) {
    std::filesystem::path tmp = path;
    tmp += ".tmp." + std::to_string(::getpid());
    try {
        write(tmp);
        std::filesystem::rename(tmp, path);
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw;
    }
}

void writeTextAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write) {
    writeAtomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp);
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
        write(out);
        out.close();
        if (!out) throw std::runtime_error("failed writing " + tmp.string());
    });
}

} // namespace freerun::io
