// A short text held in place, without the heap: words the locomotion layer writes as it runs (why
// a decision went as it did), where a std::string would allocate at every one.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace tauwalk {

template <std::size_t Capacity>
class FixedText {
 public:
  FixedText() = default;
  FixedText(std::string_view text) { Append(text); }  // NOLINT: as a string is made from one.

  FixedText& operator=(std::string_view text) {
    size_ = 0;
    return Append(text);
  }
  // What does not fit is left off (the texts written are shorter than their capacity).
  FixedText& Append(std::string_view text) {
    const std::size_t n = std::min(text.size(), Capacity - size_);
    std::copy_n(text.data(), n, chars_.data() + size_);
    size_ += n;
    return *this;
  }

  std::string_view view() const { return {chars_.data(), size_}; }
  operator std::string_view() const { return view(); }  // NOLINT: reads as the text it holds.
  std::string str() const { return std::string(view()); }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  friend bool operator==(const FixedText& a, const FixedText& b) { return a.view() == b.view(); }

 private:
  std::array<char, Capacity> chars_{};
  std::size_t size_ = 0;
};

}  // namespace tauwalk
