#pragma once
// Files that are either complete or absent: result files, checkpoints, status and report files.
//
// write_file_atomically writes a temporary file beside the target (<name>.tmp.<host>.<pid>),
// flushes it to the disk, and renames it over the target. A process killed at any point leaves the target as
// it was (absent, or the previous complete version), never half a file; what a killed writer
// leaves is its temporary, which no reader opens and the next write of the same file removes. A
// write that fails (a full disk, a file-size limit, a read-only folder) removes its temporary and
// throws lwm::Error naming the file and the system's reason.
#include <filesystem>
#include <string>
#include <string_view>

namespace lwm {

/// Writes `text` to `file` atomically; creates the parent folders. Throws lwm::Error on failure,
/// with the target unchanged and no temporary left.
void write_file_atomically(const std::filesystem::path& file, std::string_view text);

/// A payload with a one-line header that lets a reader prove it whole:
/// "<kind> sha256=<64 hex digits> size=<bytes>\n" then the payload. For binary files that
/// their own format cannot check (a torch archive loads damaged tensor data silently).
std::string seal(std::string_view payload, std::string_view kind);
/// The payload of a sealed `file`; throws lwm::Error naming the file when it cannot be read, is
/// not a sealed `kind` file, is truncated (fewer bytes than its header says) or corrupted (its
/// digest differs).
std::string unseal(const std::filesystem::path& file, std::string_view kind);

/// Removes the temporaries of `file` (<name>.tmp.<host>.<pid>) whose writer, a process of this
/// host, no longer runs; returns how many.
std::size_t remove_stale_temporaries(const std::filesystem::path& file);

}  // namespace lwm
