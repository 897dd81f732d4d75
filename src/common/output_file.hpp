#pragma once
// Outputs are written under a temporary name and renamed into place only when complete, so a
// failed or interrupted run never leaves a half-written file behind.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

namespace tpms {

// Checks that `target` can be created (its directory exists and is writable); throws Error
// naming the path otherwise. Call before long work so a bad path fails fast.
void check_writable(const std::filesystem::path& target);

// Calls write(tmp_path), then renames tmp_path to target; on any exception the temporary
// file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// Opens the temporary file for writing, calls write(f) and closes it, throwing Error naming
// the target if it cannot be opened or a write failed (disk full); atomically as above.
void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::FILE*)>& write);

// The whole of `text` as the file `target`, written atomically as above.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace tpms
