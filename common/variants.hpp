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

// One index per option of the demo: the choice of a token option; for a number option, the
// step k of its grid, value min + k * step.
using Choices = std::vector<int>;

// Throws std::logic_error if the demo's declaration breaks a rule the harness relies on
// (option count, unique keys and none the window reserves, labels usable in file names,
// number values on their grid).
void validate_demo(const gt_demo &demo);

Choices default_choices(const gt_demo &demo);

// Applies "name=label" (from --set or --mutate-gl). Throws UsageError naming the valid ones.
void apply_assignment(const gt_demo &demo, Choices &choices, const std::string &assignment,
                      const char *flag);

// Each option's current value: what draw() and reference() receive.
std::vector<gt_value> option_values(const gt_demo &demo, const Choices &choices);

bool is_number(const gt_option &option);
// The value of a number option at grid step k.
double number_at(const gt_option &option, int k);
// "repeat" for a token option, "0.25" for a number option: the label --set takes.
std::string value_label(const gt_option &option, int index);
// How many indices the option has: its choices, or its grid's points.
int index_count(const gt_option &option);
// "repeat mirrored_repeat clamp_to_edge" or "-2 .. 4 step 0.25; verified -1 0 1.5".
std::string value_summary(const gt_option &option);
// The indices headless runs verify: every choice, or the listed values.
std::vector<int> verified_indices(const gt_option &option);

// "wrap=repeat filter=nearest" for people; "wrap-repeat_filter-nearest" for file names.
std::string describe(const gt_demo &demo, const Choices &choices);
std::string file_stem(const gt_demo &demo, const Choices &choices);

// Every combination of every option, in a fixed order (the first option varies slowest).
std::vector<Choices> all_variants(const gt_demo &demo);

// Moves option `option` to its next (step 1) or previous (step -1) choice; a number option
// moves one step and stops at its ends.
void cycle(const gt_demo &demo, Choices &choices, int option, int step);

} // namespace gt

namespace gt {
// Keys the window keeps for itself (lower case; Escape is reserved too): a demo may not
// declare them.
constexpr const char *kReservedKeys = "hpqrv ";
} // namespace gt
