/// @file
/// Descriptor problems (docs/model.md §9): every issue names the JSON pointer of the offending value.
#pragma once

#include <exception>
#include <string>
#include <vector>

namespace sgfpt::io {

/// One problem of a descriptor: where it is and what is wrong.
struct Issue {
  std::string pointer;  ///< RFC 6901, e.g. "/controller/adaptation/A"; "" for the document root
  std::string message;  ///< what is wrong and what was expected
};

/// Thrown by parse_descriptor / load_descriptor with every problem found, in document order.
class DescriptorError : public std::exception {
 public:
  /// issues: every problem found, in document order (none: one "invalid descriptor" at the root).
  explicit DescriptorError(std::vector<Issue> issues);
  /// Every problem found, in document order.
  const std::vector<Issue>& issues() const { return issues_; }
  /// One line per issue, "<pointer>: <message>", the root pointer written as "/" (as the CLI
  /// prints it); control characters and invalid UTF-8 quoted from the input written as `\xNN`
  /// (printable.hpp), while issues() keeps them as they are.
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::vector<Issue> issues_;
  std::string what_;
};

/// "<pointer>: <message>" for one issue (the form the CLI prints after "error: ").
std::string to_string(const Issue& issue);

}  // namespace sgfpt::io
