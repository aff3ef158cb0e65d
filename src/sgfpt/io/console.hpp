/// @file
/// Progress and messages on stderr or stdout that a closed pipe must not stop: with
/// `sgfpt suite S.json --out D 2>&1 | head -1` the suite goes on after head has exited (the CLI
/// ignores SIGPIPE), its exit code says how the work went, and what could not be shown is lost.
#pragma once

#include <cstdio>
#include <string_view>

namespace sgfpt::io {

/// Writes `text` to `f` and flushes it; a failed write (EPIPE, a full disk) is dropped and the
/// stream's error flag cleared, so that the next line is tried again. Never throws.
void print_quietly(std::FILE* f, std::string_view text) noexcept;

}  // namespace sgfpt::io
