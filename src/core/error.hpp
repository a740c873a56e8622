// SPDX-License-Identifier: Apache-2.0
// Errors that reach the user: input errors (exit code 2) carry the deck location when known.
#pragma once
#include <algorithm>
#include <stdexcept>
#include <string>

namespace shatter {

// Where in an input file a value came from; line and column are 1-based, 0 when unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const {
    if (file.empty()) return {};
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

// A message that echoes input at length (a 4096-character name, a value of nested brackets)
// shortened to what a reader can take in: beyond kLongMessage characters, every word longer than
// kLongWord is cut to its start, and what is still too long loses its middle. Cuts fall between
// UTF-8 characters. Ordinary messages are never touched.
inline std::string shortenEcho(const std::string& message) {
  constexpr std::size_t kLongMessage = 600, kLongWord = 64;
  if (message.size() <= kLongMessage) return message;
  auto boundary = [](const std::string& s, std::size_t at) {  // to a UTF-8 character's start
    while (at > 0 && (static_cast<unsigned char>(s[at]) & 0xC0) == 0x80) --at;
    return at;
  };
  auto characters = [&](std::size_t from, std::size_t to) {
    std::size_t n = 0;
    for (std::size_t k = from; k < to; ++k)
      n += (static_cast<unsigned char>(message[k]) & 0xC0) != 0x80;
    return n;
  };
  std::string out;
  for (std::size_t i = 0; i < message.size();) {
    const std::size_t end = std::min(message.find(' ', i), message.size());
    if (end - i > kLongWord)
      out += message.substr(i, boundary(message, i + kLongWord - 4) - i) + "...(" +
             std::to_string(characters(i, end)) + " characters)";
    else
      out += message.substr(i, end - i);
    if (end < message.size()) out += ' ';
    i = end + 1;
  }
  if (out.size() <= kLongMessage) return out;
  const std::size_t head = boundary(out, kLongMessage * 2 / 3),
                    tail = boundary(out, out.size() - kLongMessage / 4);
  return out.substr(0, head) + " [...] " + out.substr(tail);
}

// Invalid user input: a deck value, a preset, a command-line option. The CLI exits with code 2.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& message, SourceLocation where = {})
      : std::runtime_error(where.str().empty() ? shortenEcho(message)
                                               : where.str() + ": " + shortenEcho(message)),
        where_(std::move(where)) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

// A run that went unstable (NaN, negative density, time-step collapse). The CLI exits with code 3.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output file that could not be written (a full disk, a vanished folder). A run stops, keeps
// its last good checkpoint, and the CLI exits with code 4.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shatter
