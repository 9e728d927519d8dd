// One-token mutants of a GLSL source (shader_watch.hpp).
#include "shader_watch.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace gt {
namespace {

bool ident_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// A float literal plus one, written as GLSL reads it ("0.5" -> "1.5", "255.0" -> "256.0").
std::string plus_one(const std::string &literal, bool is_float) {
    if (!is_float) return std::to_string(std::atol(literal.c_str()) + 1);
    char text[64];
    std::snprintf(text, sizeof text, "%.9g", std::atof(literal.c_str()) + 1.0);
    std::string t = text;
    if (t.find_first_of(".eE") == std::string::npos) t += ".0";
    return t;
}

} // namespace

std::vector<ShaderMutant> shader_mutants(const std::string &src) {
    // Swapped operators, longest first so "<=" is not taken for "<".
    static const char *const swaps[][2] = {{"+=", "-="}, {"-=", "+="}, {"*=", "/="}, {"/=", "*="},
                                           {"<=", ">="}, {">=", "<="}, {"==", "!="}, {"!=", "=="},
                                           {"&&", "||"}, {"||", "&&"}, {"+", "-"},   {"-", "+"},
                                           {"*", "/"},   {"/", "*"},   {"<", ">"},   {">", "<"}};
    std::vector<ShaderMutant> out;
    int line = 1;
    size_t line_start = 0;
    auto add = [&](size_t at, size_t len, const std::string &to) {
        ShaderMutant m;
        m.line = line;
        m.column = static_cast<int>(at - line_start) + 1;
        m.from = src.substr(at, len);
        m.to = to;
        m.source = src.substr(0, at) + to + src.substr(at + len);
        out.push_back(std::move(m));
    };
    size_t i = 0;
    bool line_is_preprocessor = false;
    auto at_line_start = [&](size_t k) {
        size_t j = line_start;
        while (j < k && (src[j] == ' ' || src[j] == '\t'))
            ++j;
        return j == k;
    };
    while (i < src.size()) {
        const char c = src[i];
        if (c == '\n') {
            ++line, ++i, line_start = i, line_is_preprocessor = false;
            continue;
        }
        if (c == '#' && at_line_start(i)) line_is_preprocessor = true;
        if (line_is_preprocessor) {
            ++i;
            continue;
        }
        if (src.compare(i, 2, "//") == 0) { // to the end of the line
            while (i < src.size() && src[i] != '\n')
                ++i;
            continue;
        }
        if (src.compare(i, 2, "/*") == 0) {
            const size_t end = src.find("*/", i + 2);
            const size_t stop = end == std::string::npos ? src.size() : end + 2;
            for (; i < stop; ++i)
                if (src[i] == '\n') ++line, line_start = i + 1;
            continue;
        }
        if (ident_char(c) && !std::isdigit(static_cast<unsigned char>(c))) { // a name
            while (i < src.size() && ident_char(src[i]))
                ++i;
            continue;
        }
        const bool starts_number = std::isdigit(static_cast<unsigned char>(c)) ||
                                   (c == '.' && i + 1 < src.size() &&
                                    std::isdigit(static_cast<unsigned char>(src[i + 1])));
        if (starts_number) {
            size_t j = i;
            bool is_float = false;
            while (j < src.size() && std::isdigit(static_cast<unsigned char>(src[j])))
                ++j;
            if (j < src.size() && src[j] == '.') {
                is_float = true;
                ++j;
                while (j < src.size() && std::isdigit(static_cast<unsigned char>(src[j])))
                    ++j;
            }
            if (j < src.size() && (src[j] == 'e' || src[j] == 'E')) {
                is_float = true;
                ++j;
                if (j < src.size() && (src[j] == '+' || src[j] == '-')) ++j;
                while (j < src.size() && std::isdigit(static_cast<unsigned char>(src[j])))
                    ++j;
            }
            add(i, j - i, plus_one(src.substr(i, j - i), is_float));
            i = j;
            continue;
        }
        if (src.compare(i, 2, "++") == 0 || src.compare(i, 2, "--") == 0) {
            i += 2;
            continue;
        }
        bool matched = false;
        for (const auto &s : swaps) {
            const size_t n = std::char_traits<char>::length(s[0]);
            if (src.compare(i, n, s[0]) == 0) {
                add(i, n, s[1]);
                i += n;
                matched = true;
                break;
            }
        }
        if (!matched) ++i;
    }
    return out;
}

} // namespace gt
