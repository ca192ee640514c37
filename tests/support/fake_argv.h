// A command line for parsers that take main's (argc, argv): the words, owned, and the array of
// pointers into them.
#pragma once

#include <string>
#include <vector>

namespace raycast {

class FakeArgv {
 public:
  FakeArgv(const std::string& program, const std::vector<std::string>& words) : words_{program} {
    words_.insert(words_.end(), words.begin(), words.end());
    for (std::string& word : words_) pointers_.push_back(word.data());
    pointers_.push_back(nullptr);  // argv[argc] is a null pointer, as in main
  }
  FakeArgv(const FakeArgv&) = delete;  // the pointers point into this object's own strings
  FakeArgv& operator=(const FakeArgv&) = delete;

  int argc() const { return int(words_.size()); }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> words_;  // program name first
  std::vector<char*> pointers_;     // one per word, then nullptr
};

}  // namespace raycast
