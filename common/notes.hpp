// Where a demo's gt_note lines go (gt_demo.h): the harness collects those of init() and of
// each draw() and places them itself, after its own output, instead of the demo printing
// between the harness's lines.
#pragma once

#include <string>
#include <vector>

namespace gt {

// While one lives, gt_note appends to `into` instead of printing; the previous target comes
// back when it goes.
class NoteCapture {
  public:
    explicit NoteCapture(std::vector<std::string> &into);
    ~NoteCapture();
    NoteCapture(const NoteCapture &) = delete;
    NoteCapture &operator=(const NoteCapture &) = delete;

  private:
    std::vector<std::string> *previous_;
};

// Appends each line of `lines` to `into` that `into` does not hold yet, in order.
void add_distinct(std::vector<std::string> &into, const std::vector<std::string> &lines);

} // namespace gt
