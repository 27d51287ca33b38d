// The exit codes of the tauwalk command, one meaning each (README.md, "Exit codes").
#pragma once

namespace tauwalk::cli {

inline constexpr int kExitOk = 0;
// The input was fine but the run or writing its output failed (disk full, permissions, ...).
inline constexpr int kExitFailure = 1;
// Bad input or usage: a scene or option that is wrong, a file that cannot be read.
inline constexpr int kExitBadInput = 2;

}  // namespace tauwalk::cli
