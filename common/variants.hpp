// A demo's options as data: choosing, naming and enumerating their combinations (variants).
#pragma once

#include "gt_demo.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace gt {

// Bad command-line input: the message names the option and lists what is valid.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One choice index per option of the demo.
using Choices = std::vector<int>;

// Throws std::logic_error if the demo's declaration breaks a rule the harness relies on
// (option count, unique keys, labels usable in file names).
void validate_demo(const gt_demo &demo);

Choices default_choices(const gt_demo &demo);

// Applies "name=label" (from --set or --mutate-gl). Throws UsageError naming the valid ones.
void apply_assignment(const gt_demo &demo, Choices &choices, const std::string &assignment,
                      const char *flag);

// The GL token of each option's current choice: what draw() and reference() receive.
std::vector<int> option_values(const gt_demo &demo, const Choices &choices);

// "wrap=repeat filter=nearest" for people; "wrap-repeat_filter-nearest" for file names.
std::string describe(const gt_demo &demo, const Choices &choices);
std::string file_stem(const gt_demo &demo, const Choices &choices);

// Every combination of every option, in a fixed order (the first option varies slowest).
std::vector<Choices> all_variants(const gt_demo &demo);

// Moves option `option` to its next (step 1) or previous (step -1) choice.
void cycle(const gt_demo &demo, Choices &choices, int option, int step);

} // namespace gt
