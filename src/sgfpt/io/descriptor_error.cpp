#include <sgfpt/io/descriptor_error.hpp>

#include <utility>

#include <sgfpt/io/printable.hpp>

namespace sgfpt::io {

std::string to_string(const Issue& issue) {
  return (issue.pointer.empty() ? std::string("/") : issue.pointer) + ": " + issue.message;
}

DescriptorError::DescriptorError(std::vector<Issue> issues) : issues_(std::move(issues)) {
  if (issues_.empty()) issues_.push_back({"", "invalid descriptor"});
  for (std::size_t i = 0; i < issues_.size(); ++i) {
    if (i > 0) what_ += '\n';
    what_ += printable(to_string(issues_[i]));  // a message to print: input quoted, escaped
  }
}

}  // namespace sgfpt::io
