#include "variants.hpp"

#include <cctype>

namespace gt {

Choices default_choices(const gt_demo &demo) {
    return Choices(demo.option_count, 0);
}

static std::string choice_list(const gt_option &opt) {
    std::string s;
    for (int k = 0; k < opt.choice_count; ++k)
        s += (k ? ", " : "") + std::string(opt.choices[k].label);
    return s;
}

static std::string option_list(const gt_demo &demo) {
    std::string s;
    for (int k = 0; k < demo.option_count; ++k)
        s += (k ? ", " : "") + std::string(demo.options[k].name);
    return demo.option_count ? s : "(this demo has no options)";
}

void apply_assignment(const gt_demo &demo, Choices &choices, const std::string &assignment,
                      const char *flag) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
        throw UsageError(std::string(flag) + " " + assignment +
                         ": expected NAME=VALUE; options: " + option_list(demo));
    const std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
    for (int k = 0; k < demo.option_count; ++k) {
        const gt_option &opt = demo.options[k];
        if (name != opt.name) continue;
        for (int c = 0; c < opt.choice_count; ++c) {
            if (value == opt.choices[c].label) {
                choices[k] = c;
                return;
            }
        }
        throw UsageError(std::string(flag) + " " + assignment + ": '" + value +
                         "' is not a value of " + name + "; valid: " + choice_list(opt));
    }
    throw UsageError(std::string(flag) + " " + assignment + ": " + demo.name + " has no option '" +
                     name + "'; options: " + option_list(demo));
}

std::vector<int> option_values(const gt_demo &demo, const Choices &choices) {
    std::vector<int> values(GT_MAX_OPTIONS, 0);
    for (int k = 0; k < demo.option_count; ++k)
        values[k] = demo.options[k].choices[choices[k]].gl;
    return values;
}

// "name=label" pairs joined by `between`, with `assign` between name and label.
static std::string join(const gt_demo &demo, const Choices &choices, const char *between,
                        const char *assign) {
    std::string s;
    for (int k = 0; k < demo.option_count; ++k)
        s += (k ? between : "") + std::string(demo.options[k].name) + assign +
             demo.options[k].choices[choices[k]].label;
    return demo.option_count ? s : "default";
}

std::string describe(const gt_demo &demo, const Choices &choices) {
    return join(demo, choices, " ", "=");
}

std::string file_stem(const gt_demo &demo, const Choices &choices) {
    return join(demo, choices, "_", "-");
}

void validate_demo(const gt_demo &demo) {
    auto bad = [&](const std::string &why) {
        throw std::logic_error(std::string("demo declaration of ") + demo.name + ": " + why);
    };
    if (demo.option_count < 0 || demo.option_count > GT_MAX_OPTIONS)
        bad("option_count must be 0.." + std::to_string(GT_MAX_OPTIONS));
    if (demo.width <= 0 || demo.height <= 0 || !demo.draw) bad("needs width, height and draw()");
    for (int k = 0; k < demo.option_count; ++k) {
        const gt_option &o = demo.options[k];
        if (o.choice_count < 1 || o.choice_count > GT_MAX_CHOICES)
            bad(std::string("option ") + o.name + " needs 1.." + std::to_string(GT_MAX_CHOICES) +
                " choices");
        for (int j = 0; j < k; ++j)
            if (std::tolower(demo.options[j].key) == std::tolower(o.key))
                bad(std::string("options ") + demo.options[j].name + " and " + o.name +
                    " share key " + o.key);
        for (int c = 0; c < o.choice_count; ++c)
            if (std::string(o.choices[c].label).find_first_of("= /") != std::string::npos)
                bad(std::string("label '") + o.choices[c].label +
                    "' may not contain '=', ' ' or '/' (--set and file names use them)");
    }
}

std::vector<Choices> all_variants(const gt_demo &demo) {
    std::vector<Choices> out;
    Choices c = default_choices(demo);
    for (;;) {
        out.push_back(c);
        int k = demo.option_count - 1;
        while (k >= 0 && ++c[k] == demo.options[k].choice_count)
            c[k--] = 0;
        if (k < 0) return out;
    }
}

void cycle(const gt_demo &demo, Choices &choices, int option, int step) {
    const int n = demo.options[option].choice_count;
    choices[option] = ((choices[option] + step) % n + n) % n;
}

} // namespace gt
