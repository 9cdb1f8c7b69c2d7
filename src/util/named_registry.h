// Entries found by name (friction models, observer functions), in the order they were
// registered, so help text and "every model" tests see the same sequence on every run.
//
//   registry.find("lugre") -> const Info* or nullptr      registry.names() -> "none | ..."
//
// An entry is one file defining `Info <maker>()`; its registration is one line X(<maker>)
// in a list macro, LIST(X), handed to SLIDERLAB_NAMED_REGISTRY. Info needs a `name` member.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sliderlab::util {

template <class Info>
class NamedRegistry {
 public:
  NamedRegistry(std::initializer_list<Info> entries) {
    for (const Info& entry : entries) add(entry);
  }

  // Throws std::logic_error for an empty or already registered name.
  void add(Info entry) {
    if (entry.name.empty()) throw std::logic_error("registry: an entry without a name");
    if (find(entry.name)) throw std::logic_error("registry: '" + entry.name + "' registered twice");
    entries_.push_back(std::move(entry));
  }

  // nullptr when no entry has that name; the pointer lives as long as the registry
  const Info* find(std::string_view name) const {
    for (const Info& entry : entries_)
      if (entry.name == name) return &entry;
    return nullptr;
  }

  const std::vector<Info>& entries() const { return entries_; }

  // "a | b | c", for help text and error messages
  std::string names(std::string_view separator = " | ") const {
    std::string text;
    for (const Info& entry : entries_) {
      if (!text.empty()) text += separator;
      text += entry.name;
    }
    return text;
  }

 private:
  std::vector<Info> entries_;  // registration order; a handful, so a linear find is enough
};

}  // namespace sliderlab::util

// Defines `function()`, returning the registry of the entries of every `Info maker()` named
// in LIST, in list order. It is built on first use, so never before the makers' own statics;
// the makers are declared inside it, where their declarations cannot clash with anything.
#define SLIDERLAB_NAMED_REGISTRY(Info, LIST, function)               \
  const ::sliderlab::util::NamedRegistry<Info>& function() {         \
    using Entry = Info;                                              \
    LIST(SLIDERLAB_NAMED_REGISTRY_DECLARE)                           \
    static const ::sliderlab::util::NamedRegistry<Info> registry = { \
        LIST(SLIDERLAB_NAMED_REGISTRY_CALL)};                        \
    return registry;                                                 \
  }
#define SLIDERLAB_NAMED_REGISTRY_DECLARE(maker) extern Entry maker();
#define SLIDERLAB_NAMED_REGISTRY_CALL(maker) maker(),
