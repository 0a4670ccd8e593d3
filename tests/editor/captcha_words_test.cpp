// The CAPTCHA word lists: the built-in one is plain words, a file is one word a line, and a
// bad file is an error naming it.
#include "editor/app/captcha_words.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "core/base/errors.h"
#include "tests/support/test_support.h"

namespace geotext::editor {
namespace {
namespace fs = std::filesystem;

fs::path write_file(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

std::string error_of(const fs::path& path) {
  try {
    load_captcha_words(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaptchaWords, TheBuiltInListIsAFewHundredDistinctPlainWords) {
  const auto& words = builtin_captcha_words();
  EXPECT_GE(words.size(), 300u);
  EXPECT_EQ(std::set<std::string>(words.begin(), words.end()).size(), words.size());
  for (const std::string& w : words) {
    EXPECT_GE(w.size(), 4u) << w;
    EXPECT_LE(w.size(), 6u) << w;
    EXPECT_EQ(w.find_first_not_of("abcdefghijklmnopqrstuvwxyz"), std::string::npos) << w;
  }
}

TEST(CaptchaWords, AFileIsOneWordALine) {
  const fs::path dir = test::make_temp_dir("captcha_words");
  const fs::path f = write_file(dir, "w.txt", "apple\n\n  Birne \r\nKäse\n\t\n");
  EXPECT_EQ(load_captcha_words(f), (std::vector<std::string>{"apple", "Birne", "Käse"}));
}

TEST(CaptchaWords, ABadFileIsAnErrorNamingIt) {
  const fs::path dir = test::make_temp_dir("captcha_words_bad");
  const std::string missing = error_of(dir / "missing.txt");
  EXPECT_NE(missing.find("cannot read the word list"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing.txt"), std::string::npos) << missing;

  const std::string empty = error_of(write_file(dir, "empty.txt", "\n  \n"));
  EXPECT_NE(empty.find("empty.txt' holds no word"), std::string::npos) << empty;

  const std::string two = error_of(write_file(dir, "two.txt", "one\ntwo words\n"));
  EXPECT_NE(two.find("two.txt' line 2 holds more than one word"), std::string::npos) << two;

  const std::string utf8 = error_of(write_file(dir, "bytes.txt", "ok\nbad\xff\n"));
  EXPECT_NE(utf8.find("bytes.txt' line 2"), std::string::npos) << utf8;
  EXPECT_NE(utf8.find("invalid UTF-8"), std::string::npos) << utf8;

  const std::string folder = error_of(dir);
  EXPECT_NE(folder.find("cannot read the word list"), std::string::npos) << folder;
}

}  // namespace
}  // namespace geotext::editor
