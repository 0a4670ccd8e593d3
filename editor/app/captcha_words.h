// The words a CAPTCHA batch (`geotext captcha`, docs/CLI.md) draws from: a built-in list of
// plain English words, or a file of the user's.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace geotext::editor {

// A few hundred lowercase words of four to six letters, in alphabetical order.
const std::vector<std::string>& builtin_captcha_words();

// One word a line (UTF-8; surrounding spaces and blank lines are skipped). Throws IoError
// naming the file when it cannot be read, InputError naming the file and line for a line
// with two words, invalid UTF-8 or over 64 bytes, and for a file that holds no word.
std::vector<std::string> load_captcha_words(const std::filesystem::path& path);

}  // namespace geotext::editor
