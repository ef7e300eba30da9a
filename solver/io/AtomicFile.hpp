#pragma once
// Outputs are written to a temporary name and renamed (docs/architecture.md, "Reliability rules"),
// so an interrupted run never leaves a half-written file.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace freerun::io {

/// Calls `write(tmpPath)` then renames tmpPath to `path`; removes tmpPath on failure.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tmp)>& write);

/// Text variant: `write(stream)` fills the file.
void writeTextAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

} // namespace freerun::io
