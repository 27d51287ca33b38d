#include "tauwalk/core/result.h"

namespace tauwalk {

std::string Error::ToString() const {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!path.empty()) out += path + ": ";
  out += message;
  return out;
}

}  // namespace tauwalk
