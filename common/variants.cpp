#include "variants.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace gt {

bool is_number(const gt_option &option) {
    return option.choices == nullptr;
}

double number_at(const gt_option &option, int k) {
    return option.min + k * option.step;
}

int index_count(const gt_option &option) {
    if (!is_number(option)) return option.choice_count;
    return static_cast<int>(std::floor((option.max - option.min) / option.step + 1e-9)) + 1;
}

// The grid step of value v, or -1 if v is off the grid or out of range.
static int grid_index(const gt_option &option, double v) {
    const double k = (v - option.min) / option.step;
    const double nearest = std::round(k);
    if (std::abs(k - nearest) > 1e-6 || nearest < 0 || nearest >= index_count(option)) return -1;
    return static_cast<int>(nearest);
}

std::string value_label(const gt_option &option, int index) {
    if (!is_number(option)) return option.choices[index].label;
    double v = number_at(option, index);
    if (std::abs(v) < option.step * 1e-9) v = 0; // no "-0"
    char text[32];
    snprintf(text, sizeof text, "%g", v);
    return text;
}

std::vector<int> verified_indices(const gt_option &option) {
    std::vector<int> out;
    if (!is_number(option))
        for (int c = 0; c < option.choice_count; ++c)
            out.push_back(c);
    else
        for (int c = 0; c < option.value_count; ++c)
            out.push_back(grid_index(option, option.values[c]));
    return out;
}

std::string value_summary(const gt_option &option) {
    std::string s;
    if (!is_number(option)) {
        for (int c = 0; c < option.choice_count; ++c)
            s += (c ? " " : "") + value_label(option, c);
        return s;
    }
    char step[32];
    snprintf(step, sizeof step, "%g", option.step);
    s = value_label(option, 0) + " .. " + value_label(option, index_count(option) - 1) + " step " +
        step + "; verified";
    for (int k : verified_indices(option))
        s += " " + value_label(option, k);
    return s;
}

Choices default_choices(const gt_demo &demo) {
    Choices c(demo.option_count, 0);
    for (int k = 0; k < demo.option_count; ++k)
        c[k] = verified_indices(demo.options[k]).front();
    return c;
}

static std::string choice_list(const gt_option &opt) {
    if (is_number(opt))
        return "a number from " + value_label(opt, 0) + " to " +
               value_label(opt, index_count(opt) - 1) + " in steps of " + [&] {
                   char t[32];
                   snprintf(t, sizeof t, "%g", opt.step);
                   return std::string(t);
               }();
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
        if (is_number(opt)) {
            char *end = nullptr;
            const double v = std::strtod(value.c_str(), &end);
            const int index = value.empty() || *end ? -1 : grid_index(opt, v);
            if (index < 0)
                throw UsageError(std::string(flag) + " " + assignment + ": '" + value +
                                 "' is not a value of " + name + "; valid: " + choice_list(opt));
            choices[k] = index;
            return;
        }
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

std::vector<gt_value> option_values(const gt_demo &demo, const Choices &choices) {
    std::vector<gt_value> values(GT_MAX_OPTIONS, gt_value{0, 0.0});
    for (int k = 0; k < demo.option_count; ++k) {
        const gt_option &o = demo.options[k];
        if (is_number(o)) {
            const double v = std::stod(value_label(o, choices[k])); // the value as shown
            values[k] = {static_cast<int>(std::lround(v)), v};
        } else {
            values[k] = {o.choices[choices[k]].gl, static_cast<double>(o.choices[choices[k]].gl)};
        }
    }
    return values;
}

// "name=label" pairs joined by `between`, with `assign` between name and label.
static std::string join(const gt_demo &demo, const Choices &choices, const char *between,
                        const char *assign) {
    std::string s;
    for (int k = 0; k < demo.option_count; ++k)
        s += (k ? between : "") + std::string(demo.options[k].name) + assign +
             value_label(demo.options[k], choices[k]);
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
    if (demo.update && !demo.reset)
        bad("an animated demo (update) needs reset(): every headless frame starts from it");
    for (int k = 0; k < demo.option_count; ++k) {
        const gt_option &o = demo.options[k];
        if (!o.name || !o.param) bad("option " + std::to_string(k) + " needs a name and param");
        if (std::strchr(kReservedKeys, std::tolower(o.key)) || o.key == 27 || !std::isalnum(o.key))
            bad(std::string("option ") + o.name + ": key '" + o.key +
                "' is the window's (H overlay, V view, R reset, P screenshot, Q/Esc quit, "
                "Space pause) or not a letter or digit");
        if (is_number(o)) {
            if (!(o.step > 0) || !(o.max >= o.min) || index_count(o) > 100000)
                bad(std::string("number option ") + o.name + " needs min <= max and step > 0");
            if (o.value_count < 1 || o.value_count > GT_MAX_CHOICES)
                bad(std::string("number option ") + o.name + " needs 1.." +
                    std::to_string(GT_MAX_CHOICES) + " verified values");
            for (int c = 0; c < o.value_count; ++c)
                if (grid_index(o, o.values[c]) < 0)
                    bad(std::string("number option ") + o.name + ": value " +
                        std::to_string(o.values[c]) + " is not min + k * step within [min, max]");
        } else if (o.choice_count < 1 || o.choice_count > GT_MAX_CHOICES) {
            bad(std::string("option ") + o.name + " needs 1.." + std::to_string(GT_MAX_CHOICES) +
                " choices");
        }
        for (int j = 0; j < k; ++j)
            if (std::tolower(demo.options[j].key) == std::tolower(o.key))
                bad(std::string("options ") + demo.options[j].name + " and " + o.name +
                    " share key " + o.key);
        for (int c = 0; c < o.choice_count; ++c)
            if (std::string(o.choices[c].label).find_first_of("= /,") != std::string::npos)
                bad(std::string("label '") + o.choices[c].label +
                    "' may not contain '=', ' ', ',' or '/' (--set, reports and file names use "
                    "them)");
    }
}

std::vector<Choices> all_variants(const gt_demo &demo) {
    std::vector<std::vector<int>> axes;
    for (int k = 0; k < demo.option_count; ++k)
        axes.push_back(verified_indices(demo.options[k]));
    std::vector<Choices> out;
    std::vector<int> at(demo.option_count, 0); // position along each axis
    for (;;) {
        Choices c(demo.option_count);
        for (int k = 0; k < demo.option_count; ++k)
            c[k] = axes[k][at[k]];
        out.push_back(c);
        int k = demo.option_count - 1;
        while (k >= 0 && ++at[k] == static_cast<int>(axes[k].size()))
            at[k--] = 0;
        if (k < 0) return out;
    }
}

void cycle(const gt_demo &demo, Choices &choices, int option, int step) {
    const gt_option &o = demo.options[option];
    const int n = index_count(o);
    if (is_number(o))
        choices[option] = std::min(n - 1, std::max(0, choices[option] + step));
    else
        choices[option] = ((choices[option] + step) % n + n) % n;
}

} // namespace gt
