#include "board_factory.h"

#include <map>
#include <stdexcept>

namespace sepia {
namespace {

std::map<std::string, BoardMaker>& registry() {
  static std::map<std::string, BoardMaker> r{
      {"model",
       [](const char* name, const BoardSpec& s) -> std::unique_ptr<Board> {
         return std::make_unique<BoardModel>(name, s.id, s.timing);
       }},
      {"rtl",
       [](const char* name, const BoardSpec& s) -> std::unique_ptr<Board> {
         return std::make_unique<BoardRtl>(name, s.id, s.timing, s.trace, s.ops);
       }},
  };
  return r;
}

}  // namespace

void register_board_model(const std::string& fidelity, BoardMaker make) {
  registry()[fidelity] = std::move(make);
}

std::vector<std::string> board_models() {
  std::vector<std::string> names;
  for (const auto& [name, make] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Board> make_board(const std::string& fidelity, const char* name,
                                  const BoardSpec& spec) {
  const auto it = registry().find(fidelity);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : board_models()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("no board model \"" + fidelity + "\" (known: " + known + ")");
  }
  return it->second(name, spec);
}

}  // namespace sepia
