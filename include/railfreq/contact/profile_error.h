#pragma once
/// A user error in a profile or Δr file, carrying its location.
///   what() == "file:line:column: error: message"   (":column" omitted when column == 0,
///                                                    ":line" too when line == 0, e.g. a
///                                                    missing or empty file)
#include <stdexcept>
#include <string>

namespace railfreq::contact {

class ProfileError : public std::runtime_error {
 public:
  ProfileError(std::string file, int line, std::string message);
  /// `column`: 1-based column of the offending field on `line` (0: the whole line).
  ProfileError(std::string file, int line, int column, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

}  // namespace railfreq::contact
