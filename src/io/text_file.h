#pragma once
// Whole files in and out, for every stage: the one reader of a file's bytes
// and the one atomic writer (a temporary file, flushed, then renamed).
#include <string>

namespace polyaudit {

/// Reads the whole file at `path` into *text; false and *err
/// ("<path>: cannot open: <reason>") when it cannot be read.
bool read_text_file(const std::string& path, std::string* text, std::string* err);

/// True when `path` may be replaced by a write: absent, or a regular file
/// (a device, FIFO, socket or folder is refused, with *err naming it).
bool writable_target(const std::string& path, std::string* err);

/// Writes `text` to `path` through a fresh temporary file beside it (mkstemp:
/// created exclusively, never through a symlink) and a rename, so that
/// readers see the old file or the new one, never a part. A target that is
/// not a regular file is refused. False and *err ("<path>: cannot write:
/// <reason>") on failure; the old file is then kept.
bool write_file_atomically(const std::string& path, const std::string& text, std::string* err);

/// Takes an exclusive advisory lock (flock) on `path`, creating it if absent;
/// the descriptor holds it until closed. -1 and *err ("<path>: in use by
/// another polyaudit run") when another process holds it.
int lock_file(const std::string& path, std::string* err);

/// A 64-bit FNV-1a hash of text, as 16 hex digits (signatures, bucket ids).
std::string content_hash(const std::string& text);

}  // namespace polyaudit
