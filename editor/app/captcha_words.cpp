#include "editor/app/captcha_words.h"

#include <fstream>
#include <sstream>

#include "core/base/errors.h"
#include "core/font/utf8.h"

namespace geotext::editor {
namespace {

// Plain lowercase English words of four to six letters: short enough to fit a smooth
// region of a model at a readable size, common enough to be typed back without doubt.
const char* kWords = R"(
able acid aged also area army away baby back ball band bank base bath bear beat been
beer bell belt best bird blow blue boat body bold bone book boot born boss both bowl
bread brick bride brief bring broad brown build burn busy cabin cable cake calm camel
camp canal candy card care cargo carry case cash cast cave chain chair chalk charm
cheap check chess chest chief child chin city clay clean clear clerk cliff climb clock
cloud coach coal coast coat code coin cold comb cook cool copy coral corn couch cover
crab crane cream crisp crow crown cube curve daily dance dark dawn deal dear deck deep
deer desk dial dice diet dish dock dome door dose dove draft dream dress drift drink
drive drum duck dune dust eagle early earth east echo edge eight elbow empty enjoy
equal event exact fable face fact fair farm fast feast fern field film find fire firm
fish five flag flame flat fleet float flock floor flour fluid flute foam fold folk
food foot forest fork form fort frame fresh frog frost fruit fuel game garden gate
gear gift glad glass globe glove glow goat gold golf good grain grape grass green grid
grill group guard guest guide habit hall hand happy harbor hard harp hawk head heart
heat hedge help herb hero hill hint hive hold home honey hook hope horn horse hotel
hour house humor hunt idea inch index iron island ivory jacket jelly jewel join joke
judge juice jump jungle kayak keen kettle kind king kite knee knife knot label lake
lamp land large laser lawn leaf lemon level light lily lime line linen lion list lodge
logic loud lucky lunar lunch magic maple march market mask meadow melon metal mild
milk mill mind mint model money moon moss motor mouse music nail name navy neat nest
night noble north note novel oasis ocean olive onion opera orbit organ otter paint
palm panda paper park party pasta path peach pearl pencil piano pilot pine pizza plain
plant plate plum poem polar pond pool port pride print prize proud pulse puppy quest
quiet quilt rabbit radio rain ranch rapid raven reef ridge ring river road robin rock
roof rope rose royal ruby rural sail salad salt sand scale scarf school scout seal
seed shade shelf shell shine ship shore silk silver sing slope smile snow soap sock
sofa solar song soup space spark spice spoon spring square stamp star steam stone
storm story straw stream sugar summer swan sweet swift table tail tank tent theme
tiger toast tomato tool tower town track trail train tree tribe truck tulip tune
turtle twig uncle union urban valley value velvet violet voice wagon walk wall warm
water wave whale wheat wheel wind window wing winter wolf wood wool world yard yarn
yellow young zebra zero
)";

}  // namespace

const std::vector<std::string>& builtin_captcha_words() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> out;
    std::istringstream in(kWords);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
  }();
  return words;
}

std::vector<std::string> load_captcha_words(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read the word list '" + path.string() + "': it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read the word list '" + path.string() + "'");
  std::vector<std::string> words;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a file from Windows
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;  // blank lines separate nothing
    const size_t last = line.find_last_not_of(" \t");
    const std::string word = line.substr(first, last - first + 1);
    const std::string where = "the word list '" + path.string() + "' line " + std::to_string(number);
    if (word.find_first_of(" \t") != std::string::npos)
      throw InputError(where + " holds more than one word ('" + word + "'); give one word a line");
    decode_utf8(word, where);  // throws InputError naming the byte
    if (word.size() > 64)
      throw InputError(where + " is longer than 64 bytes; a CAPTCHA word must fit on the model");
    words.push_back(word);
  }
  if (in.bad()) throw IoError("cannot read the word list '" + path.string() + "'");
  if (words.empty()) throw InputError("the word list '" + path.string() + "' holds no word");
  return words;
}

}  // namespace geotext::editor
