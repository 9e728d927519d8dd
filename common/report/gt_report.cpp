// gt_report: what `./gltexlab run` leaves under out/, turned into out/report.md and the gallery
// out/index.html, and the README's demo table from the demos' own declarations.
//
//   gt_report run --out DIR --references DIR [--backend B] [--driver D] [--mesa VERSION]
//                 [--total-ms MS] DEMO...
//       reads DIR/DEMO/report.csv (RFC 4180), DIR/DEMO/status ("exit N" or "signal NAME", as
//       the driver saw the demo end) and DIR/DEMO/stderr.log; writes DIR/report.md and
//       DIR/index.html; prints the run's summary line; exits 0 if every demo ran and every
//       variant passed, 1 if not, 2 on bad arguments or an unwritable report.
//   gt_report readme README.md [--check]
//       reads `DEMO --describe` output of every demo on stdin and writes (or, with --check,
//       compares) the table between <!-- demos:begin --> and <!-- demos:end -->.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------------------------------------
// CSV (RFC 4180): fields separated by commas, a field in double quotes may hold commas, line
// breaks and doubled quotes. Both CRLF and LF end a record.
std::vector<std::vector<std::string>> parse_csv(const std::string &text, const std::string &path) {
    std::vector<std::vector<std::string>> records;
    std::vector<std::string> record;
    std::string field;
    bool quoted = false, field_started = false;
    int line = 1;
    auto end_field = [&] {
        record.push_back(field);
        field.clear();
        field_started = false;
    };
    auto end_record = [&] {
        end_field();
        records.push_back(record);
        record.clear();
    };
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < text.size() && text[i + 1] == '"') {
                    field += '"';
                    ++i;
                } else {
                    quoted = false;
                    if (i + 1 < text.size() && text[i + 1] != ',' && text[i + 1] != '\n' &&
                        text[i + 1] != '\r')
                        throw std::runtime_error(path + ": line " + std::to_string(line) +
                                                 ": text after a closing quote");
                }
            } else {
                if (c == '\n') ++line;
                field += c;
            }
        } else if (c == '"' && !field_started && field.empty()) {
            quoted = field_started = true;
        } else if (c == ',') {
            end_field();
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            // CRLF: the LF ends the record
        } else if (c == '\n') {
            end_record();
            ++line;
        } else {
            field += c;
            field_started = true;
        }
    }
    if (quoted) throw std::runtime_error(path + ": line " + std::to_string(line) + ": unterminated quote");
    if (field_started || !field.empty() || !record.empty()) end_record(); // no final newline
    return records;
}

std::string read_file(const fs::path &p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p.string() + ": cannot read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string trim(const std::string &s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string last_line(const std::string &text) {
    std::istringstream in(text);
    std::string line, last;
    while (std::getline(in, line))
        if (!trim(line).empty()) last = trim(line);
    return last;
}

// ---------------------------------------------------------------------------------------------
// Escaping.
std::string html(const std::string &s) {
    std::string o;
    for (const char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        case '\'': o += "&#39;"; break;
        default: o += c;
        }
    }
    return o;
}

// A relative URL from a relative path: every byte outside the unreserved set and '/' encoded.
std::string url(const std::string &path) {
    static const char *hex = "0123456789ABCDEF";
    std::string o;
    for (const unsigned char c : path) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
            o += static_cast<char>(c);
        } else {
            o += '%';
            o += hex[c >> 4];
            o += hex[c & 15];
        }
    }
    return o;
}

std::string md(const std::string &s) {
    std::string o;
    for (const char c : s) {
        if (c == '|' || c == '\\' || c == '`' || c == '*' || c == '<')
            o += '\\';
        o += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return o;
}

std::string id_of(const std::string &s) {
    std::string o;
    for (const unsigned char c : s)
        o += std::isalnum(c) || c == '-' || c == '_' ? static_cast<char>(c) : '-';
    return o;
}

std::string fixed(double v, int digits) {
    if (std::isnan(v)) return "-";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char b[64];
    snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

double number(const std::string &s) {
    if (s.empty()) return NAN;
    char *end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    return *end ? NAN : v;
}

// ---------------------------------------------------------------------------------------------
// What a run left behind.
struct Row {
    std::string variant, backend, renderer, result, golden, stem, reason, outside;
    double max_error = NAN, mean_error = NAN, psnr = NAN;
    double render_ms = NAN, reference_ms = NAN, verify_ms = NAN;
    bool pass() const { return result == "pass"; }
    // The Mesa defect (tests/expected_failures.txt) this failing row is kept for, or "".
    std::string known_defect;
    bool counts_as_failure() const { return !pass() && known_defect.empty(); }
};

struct Demo {
    std::string name;
    std::vector<Row> rows;
    bool has_csv = false;
    std::string csv_error;
    bool has_status = false;
    bool signaled = false;
    int exit_code = 0;
    std::string signal_name;
    std::string stderr_last;
    std::vector<std::string> unreported_stems; // renders without a report row (a crash)

    int failed_rows() const {
        return static_cast<int>(std::count_if(rows.begin(), rows.end(),
                                              [](const Row &r) { return r.counts_as_failure(); }));
    }
    int expected_rows() const {
        return static_cast<int>(std::count_if(rows.begin(), rows.end(),
                                              [](const Row &r) { return !r.known_defect.empty(); }));
    }
    bool crashed() const { return has_status && signaled; }
    // A problem of the demo as a whole (not of one variant): its kind ("crashed", "failed",
    // "did not run") and what happened, or an empty kind if none.
    std::pair<std::string, std::string> trouble() const {
        const std::string err = stderr_last.empty() ? "" : "; stderr: " + stderr_last;
        const std::string n = std::to_string(rows.size()) +
                              (rows.size() == 1 ? " variant" : " variants");
        const std::string code = "exit " + std::to_string(exit_code);
        if (!csv_error.empty()) return {"failed", "unreadable report: " + csv_error + err};
        if (!has_status && !has_csv) return {"did not run", ""};
        if (crashed()) return {"crashed", signal_name + " after " + n + err};
        if (has_status && exit_code != 0 && rows.empty())
            return {"failed", code + " with no report rows" + err};
        if (has_status && exit_code == 2) return {"failed", "usage error, " + code + err};
        if (has_status && exit_code != 0 && failed_rows() == 0)
            return {"failed", code + " although " + n + " passed" + err};
        if (rows.empty()) return {"failed", "no report rows" + err};
        return {"", ""};
    }
    // The same as one phrase: "crashed (SIGSEGV after 1 variant)".
    std::string problem() const {
        const auto t = trouble();
        if (t.first.empty() || t.second.empty()) return t.first;
        return t.first + " (" + t.second + ")";
    }
    bool ok() const { return problem().empty() && failed_rows() == 0; }
};

void read_status(Demo &d, const fs::path &dir) {
    const fs::path status = dir / "status";
    if (fs::exists(status)) {
        std::istringstream in(read_file(status));
        std::string kind, value;
        in >> kind >> value;
        if (kind == "signal") {
            d.has_status = d.signaled = true;
            d.signal_name = value.empty() ? "unknown signal" : value;
        } else if (kind == "exit") {
            d.has_status = true;
            d.exit_code = std::atoi(value.c_str());
        } else {
            throw std::runtime_error(status.string() + ": expected 'exit N' or 'signal NAME'");
        }
    }
    const fs::path err = dir / "stderr.log";
    if (fs::exists(err)) d.stderr_last = last_line(read_file(err));
}

void read_rows(Demo &d, const fs::path &dir) {
    const fs::path csv = dir / "report.csv";
    if (!fs::exists(csv)) return;
    d.has_csv = true;
    std::vector<std::vector<std::string>> records;
    try {
        records = parse_csv(read_file(csv), csv.string());
    } catch (const std::exception &e) {
        d.csv_error = e.what();
        return;
    }
    if (records.empty()) return; // a demo that died before its header
    std::map<std::string, size_t> col;
    for (size_t k = 0; k < records[0].size(); ++k)
        col[trim(records[0][k])] = k;
    // The columns by name; "pass" and "file" are what report.csv called result and stem first.
    auto index = [&](std::initializer_list<const char *> names) -> long {
        for (const char *n : names)
            if (col.count(n)) return static_cast<long>(col[n]);
        return -1;
    };
    const long result = index({"result", "pass"}), stem = index({"stem", "file"});
    if (result < 0 || stem < 0) {
        d.csv_error = csv.string() + ": header has no result or stem column";
        return;
    }
    const long variant = index({"variant"}), backend = index({"backend"}),
               renderer = index({"renderer"}), golden = index({"golden"}),
               reason = index({"reason"}), outside = index({"outside"}),
               max_error = index({"max_error"}), mean_error = index({"mean_error"}),
               psnr = index({"psnr_db"}), render_ms = index({"render_ms"}),
               reference_ms = index({"reference_ms"}), verify_ms = index({"verify_ms"});
    for (size_t k = 1; k < records.size(); ++k) {
        const auto &rec = records[k];
        if (rec.size() == 1 && rec[0].empty()) continue; // blank line
        auto get = [&](long c) { return c >= 0 && static_cast<size_t>(c) < rec.size() ? rec[c] : ""; };
        if (rec.size() < records[0].size()) {
            // A row cut short: the demo died while writing it. Keep what it says, as a failure.
            Row r;
            r.variant = get(variant);
            r.stem = get(stem);
            r.result = "FAIL";
            r.reason = "report row cut short (" + std::to_string(rec.size()) + " of " +
                       std::to_string(records[0].size()) + " fields)";
            if (!r.stem.empty()) d.rows.push_back(r);
            continue;
        }
        Row r;
        r.variant = get(variant);
        r.backend = get(backend);
        r.renderer = get(renderer);
        r.result = get(result) == "pass" ? "pass" : "FAIL";
        r.golden = get(golden);
        r.stem = get(stem);
        r.reason = get(reason);
        r.outside = get(outside);
        r.max_error = number(get(max_error));
        r.mean_error = number(get(mean_error));
        r.psnr = number(get(psnr));
        r.render_ms = number(get(render_ms));
        r.reference_ms = number(get(reference_ms));
        r.verify_ms = number(get(verify_ms));
        if (r.stem.empty() || r.stem.find('/') != std::string::npos || r.stem[0] == '.') {
            d.csv_error = csv.string() + ": line " + std::to_string(k + 1) +
                          ": stem '" + r.stem + "' is not a file name";
            return;
        }
        d.rows.push_back(r);
    }
}

bool ends_with(const std::string &s, const std::string &tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void find_unreported(Demo &d, const fs::path &dir) {
    if (!fs::is_directory(dir)) return;
    std::set<std::string> reported;
    for (const auto &r : d.rows)
        reported.insert(r.stem);
    std::set<std::string> stems;
    for (const auto &e : fs::directory_iterator(dir)) {
        std::string n = e.path().filename().string();
        if (!ends_with(n, ".png")) continue;
        n.resize(n.size() - 4);
        for (const char *kind : {".expected", ".diff", ".mask"})
            if (ends_with(n, kind)) n.resize(n.size() - std::string(kind).size());
        if (!reported.count(n)) stems.insert(n);
    }
    d.unreported_stems.assign(stems.begin(), stems.end());
}

struct Run {
    fs::path out, references;
    std::string backend, driver, mesa;
    double total_ms = NAN;
    std::vector<Demo> demos;

    int variants() const {
        int n = 0;
        for (const auto &d : demos) n += static_cast<int>(d.rows.size());
        return n;
    }
    int failed() const {
        int n = 0;
        for (const auto &d : demos) n += d.failed_rows();
        return n;
    }
    int expected() const { // failing rows that are listed Mesa defects
        int n = 0;
        for (const auto &d : demos) n += d.expected_rows();
        return n;
    }
    int passed() const { return variants() - failed() - expected(); }
    int crashed() const {
        return static_cast<int>(
            std::count_if(demos.begin(), demos.end(), [](const Demo &d) { return d.crashed(); }));
    }
    int demo_problems() const {
        return static_cast<int>(std::count_if(demos.begin(), demos.end(), [](const Demo &d) {
            return !d.problem().empty();
        }));
    }
    bool ok() const {
        return std::all_of(demos.begin(), demos.end(), [](const Demo &d) { return d.ok(); });
    }
    // The worst variant by max error, or nullptr.
    std::pair<const Demo *, const Row *> worst() const {
        std::pair<const Demo *, const Row *> w{nullptr, nullptr};
        for (const auto &d : demos)
            for (const auto &r : d.rows)
                if (!std::isnan(r.max_error) && (!w.second || r.max_error > w.second->max_error))
                    w = {&d, &r};
        return w;
    }
    std::string renderers() const {
        std::set<std::string> s;
        for (const auto &d : demos)
            for (const auto &r : d.rows)
                if (!r.renderer.empty()) s.insert(r.renderer);
        std::string o;
        for (const auto &x : s) o += (o.empty() ? "" : ", ") + x;
        return o;
    }
};

std::string plural(int n, const char *one, const char *many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string time_text(double ms) {
    if (std::isnan(ms)) return "-";
    if (ms < 1000) return fixed(ms, 0) + " ms";
    return fixed(ms / 1000, 1) + " s";
}

// One line: what ran, how many variants passed and failed, and every demo that did not finish.
// Failing rows that tests/expected_failures.txt lists for this driver ("DEMO DRIVER STEM
// REASON"), and that fail the way a defect does (pixels outside the bounds, nothing else), are
// Mesa defects kept as expected failures: shown as such, not counted as failures.
void mark_known_defects(Run &run, const std::string &list) {
    std::ifstream in(list);
    if (!in) throw std::runtime_error(list + ": cannot open the expected-failure list");
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string demo, driver, stem, reason;
        if (!(words >> demo >> driver >> stem) || demo[0] == '#') continue;
        std::getline(words >> std::ws, reason);
        if (driver != run.driver) continue;
        for (auto &d : run.demos)
            for (auto &r : d.rows)
                if (d.name == demo && r.stem == stem && !r.pass() &&
                    std::atol(r.outside.c_str()) > 0 &&
                    r.reason.find("pixels outside the bound") != std::string::npos)
                    r.known_defect = reason.empty() ? "listed" : reason;
    }
}

std::string summary_line(const Run &run) {
    std::string s = plural(static_cast<int>(run.demos.size()), "demo", "demos") + ", " +
                    plural(run.variants(), "variant", "variants") + ": " +
                    std::to_string(run.passed()) + " pass, " + std::to_string(run.failed()) +
                    " fail";
    if (run.expected() > 0)
        s += ", " + plural(run.expected(), "expected failure", "expected failures") +
             " (Mesa defects, tests/expected_failures.txt)";
    std::map<std::string, std::vector<std::string>> by_kind;
    for (const auto &d : run.demos) {
        const auto t = d.trouble();
        if (t.first.empty()) continue;
        by_kind[t.first].push_back(t.second.empty() ? d.name : d.name + " (" + t.second + ")");
    }
    for (const char *kind : {"crashed", "failed", "did not run"}) {
        const auto it = by_kind.find(kind);
        if (it == by_kind.end()) continue;
        s += "; " + plural(static_cast<int>(it->second.size()), "demo ", "demos ") + kind + ":";
        for (size_t k = 0; k < it->second.size(); ++k) s += (k ? ", " : " ") + it->second[k];
    }
    return s;
}

// ---------------------------------------------------------------------------------------------
// out/report.md
void write_markdown(const Run &run, std::ostream &o) {
    o << "# gltexlab run: " << (run.ok() ? "pass" : "FAIL") << "\n\n";
    o << md(summary_line(run)) << ".\n\n";
    const auto w = run.worst();
    o << "| | |\n|---|---|\n";
    o << "| demos | " << run.demos.size() << " |\n";
    o << "| variants | " << run.variants() << " |\n";
    o << "| passed | " << run.passed() << " |\n";
    o << "| failed | " << run.failed() << " |\n";
    o << "| expected failures (Mesa defects) | " << run.expected() << " |\n";
    o << "| crashed demos | " << run.crashed() << " |\n";
    o << "| worst error | "
      << (w.second ? fixed(w.second->max_error, 2) + "/255 (" + md(w.first->name) + " " +
                         md(w.second->variant) + ")"
                   : std::string("-"))
      << " |\n";
    o << "| total time | " << time_text(run.total_ms) << " |\n";
    o << "| backend | " << md(run.backend.empty() ? "-" : run.backend) << " |\n";
    o << "| driver | " << md(run.driver.empty() ? run.renderers() : run.driver) << " |\n";
    o << "| Mesa | " << md(run.mesa.empty() ? "-" : run.mesa) << " |\n\n";

    if (!run.ok()) {
        o << "## Failures\n\n";
        for (const auto &d : run.demos) {
            const std::string p = d.problem();
            if (!p.empty()) o << "- **" << md(d.name) << "**: " << md(p) << "\n";
            for (const auto &r : d.rows) {
                if (!r.counts_as_failure()) continue;
                std::string why = r.reason.empty() ? "(no reason given)" : r.reason;
                if (r.golden != "ok" && !r.golden.empty() && r.golden != "not compared")
                    why += "; golden: " + r.golden;
                o << "- **" << md(d.name) << "** " << md(r.variant) << ": " << md(why) << "\n";
            }
        }
        o << "\n";
    }

    if (run.expected() > 0) {
        o << "## Expected failures (Mesa defects)\n\n";
        for (const auto &d : run.demos)
            for (const auto &r : d.rows)
                if (!r.known_defect.empty())
                    o << "- **" << md(d.name) << "** " << md(r.variant) << ": " << md(r.known_defect)
                      << "; " << md(r.reason) << "\n";
        o << "\n";
    }

    o << "## Variants\n\n";
    o << "| demo | variant | result | max error /255 | mean error | PSNR dB | outside | golden | "
         "render ms |\n";
    o << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto &d : run.demos) {
        for (const auto &r : d.rows) {
            // "ok" only where a golden image was compared; every other state by its name.
            const std::string golden = r.golden.empty() ? "-" : r.golden;
            o << "| " << md(d.name) << " | " << md(r.variant) << " | "
              << (r.known_defect.empty() ? r.result : "expected FAIL") << " | "
              << fixed(r.max_error, 2) << " | " << fixed(r.mean_error, 3) << " | "
              << fixed(r.psnr, 1) << " | " << md(r.outside.empty() ? "-" : r.outside) << " | "
              << md(golden) << " | " << fixed(r.render_ms, 1) << " |\n";
        }
        const std::string p = d.problem();
        if (!p.empty()) o << "| " << md(d.name) << " | (" << md(p) << ") | FAIL | | | | | | |\n";
    }
}

// ---------------------------------------------------------------------------------------------
// out/index.html
const char *kStyle = R"CSS(
body{font-family:"DejaVu Sans",sans-serif;background:#1e1e1e;color:#e8e8e8;margin:16px}
h1{font-size:22px;margin:0 0 12px}h2{font-size:18px;margin:24px 0 8px}
a{color:#8cf}.pass{color:#7d7}.fail{color:#f77;font-weight:bold}.expected{color:#fc6}
table.summary{border-collapse:collapse;margin-bottom:12px}
table.summary th,table.summary td{text-align:left;padding:2px 12px 2px 0;vertical-align:top}
table.summary th{color:#aaa;font-weight:normal}
ul.failures li{margin:2px 0}
.problem{color:#f77;margin:4px 0 8px}
.row{display:flex;flex-wrap:nowrap;gap:10px;overflow-x:auto;white-space:nowrap;
  padding:8px;margin:0 0 8px;background:#282828;border-left:4px solid #4a4;align-items:flex-start}
.row.failed{border-left-color:#e44;background:#302424}
.label{flex:0 0 220px;white-space:normal;font-size:13px;line-height:1.4}
.label .variant{font-weight:bold;font-size:14px}
.label .reason{color:#f99}
figure{flex:0 0 auto;margin:0;width:200px}
figure img,figure .missing{display:block;width:200px;height:200px;object-fit:contain;
  image-rendering:pixelated;background:#111;border:1px solid #555}
figure .missing{box-sizing:border-box;display:flex;align-items:center;justify-content:center;
  text-align:center;white-space:normal;font-size:12px;color:#999;padding:8px;border-style:dashed}
figure img.broken{border:2px solid #f44}
figcaption{font-size:12px;white-space:normal;margin-top:4px;color:#ccc}
figcaption b{color:#eee}figcaption .path{color:#888;word-break:break-all}
)CSS";

// Marks every image that did not load, so a broken one is seen (and counted by the tests).
const char *kScript = R"JS(
window.addEventListener('load', function () {
  var broken = 0;
  for (var i = 0; i < document.images.length; ++i) {
    var img = document.images[i];
    if (img.complete && img.naturalWidth > 0) { img.classList.add('loaded'); continue; }
    img.classList.add('broken'); ++broken;
    var note = document.createElement('div');
    note.className = 'missing'; note.textContent = 'image did not load: ' + img.getAttribute('src');
    img.parentNode.insertBefore(note, img.nextSibling);
  }
  document.body.setAttribute('data-broken-images', String(broken));
  document.body.setAttribute('data-images-checked', String(document.images.length));
});
)JS";

struct Gallery {
    const Run &run;
    std::ostream &o;

    // A figure: the image if the file exists (path relative to out/), else a placeholder.
    void figure(const std::string &caption_variant, const std::string &what,
                const fs::path &rel, const std::string &absent) {
        o << "<figure>";
        const bool present = fs::is_regular_file(run.out / rel);
        if (present)
            o << "<img src=\"" << html(url(rel.generic_string())) << "\" alt=\""
              << html(what + " of " + caption_variant) << "\" loading=\"eager\">";
        else
            o << "<div class=\"missing\">" << html(absent) << "</div>";
        o << "<figcaption><b>" << html(what) << "</b><br>" << html(caption_variant);
        if (present) o << "<br><span class=\"path\">" << html(rel.generic_string()) << "</span>";
        o << "</figcaption></figure>\n";
    }

    fs::path golden_rel(const std::string &demo, const std::string &stem) const {
        const fs::path golden = fs::absolute(run.references) / demo / (stem + ".png");
        return fs::relative(golden.lexically_normal(), fs::absolute(run.out).lexically_normal());
    }

    void row(const Demo &d, const Row *r, const std::string &stem) {
        const bool failed = !r || r->counts_as_failure();
        const std::string label = d.name + " " + (r ? r->variant : stem);
        o << "<div class=\"row" << (failed ? " failed" : "") << "\" id=\""
          << html(id_of("v-" + d.name + "-" + stem)) << "\" data-stem=\"" << html(stem) << "\">\n";
        o << "<div class=\"label\"><div class=\"variant\">" << html(r ? r->variant : stem)
          << "</div><div>" << html(d.name) << "</div>";
        if (r) {
            if (!r->known_defect.empty())
                o << "<div class=\"expected\">expected failure: Mesa defect, "
                  << html(r->known_defect) << "</div>";
            else
                o << "<div class=\"" << (r->pass() ? "pass" : "fail") << "\">" << html(r->result)
                  << "</div>";
            o << "<div>max error " << fixed(r->max_error, 2) << "/255, mean "
              << fixed(r->mean_error, 3) << ", PSNR " << fixed(r->psnr, 1) << " dB</div>";
            o << "<div>outside the bound: " << html(r->outside.empty() ? "-" : r->outside)
              << " px</div>";
            o << "<div>golden: " << html(r->golden.empty() ? "-" : r->golden) << "</div>";
            o << "<div>render " << fixed(r->render_ms, 1) << " ms, reference "
              << fixed(r->reference_ms, 1) << " ms, verify " << fixed(r->verify_ms, 1)
              << " ms</div>";
            if (!r->reason.empty())
                o << "<div class=\"reason\">" << html(r->reason) << "</div>";
        } else {
            o << "<div class=\"fail\">no report row</div><div class=\"reason\">the demo stopped "
                 "before it reported this variant</div>";
        }
        o << "</div>\n";
        const fs::path dir = d.name;
        figure(label, "GL render", dir / (stem + ".png"), "no render was written");
        figure(label, "expected (reference ideal)", dir / (stem + ".expected.png"),
               "no expected image was written");
        const fs::path golden = golden_rel(d.name, stem);
        figure(label, "golden image", golden,
               "no golden image: " + (run.references / d.name / (stem + ".png")).generic_string() +
                   " does not exist");
        figure(label, "|render - ideal| x16", dir / (stem + ".diff.png"),
               failed ? "no difference image was written" : "no difference image: the variant passed");
        figure(label, "mask: red = outside the bound", dir / (stem + ".mask.png"),
               failed ? "no mask was written" : "no mask: the variant passed");
        o << "</div>\n";
    }

    void write() {
        const auto w = run.worst();
        const std::string verdict = run.ok() ? "pass" : "FAIL";
        o << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>gltexlab "
             "run: "
          << html(verdict) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
        o << "<h1>gltexlab run: <span class=\"" << (run.ok() ? "pass" : "fail") << "\">"
          << html(verdict) << "</span></h1>\n";
        o << "<table class=\"summary\">\n";
        auto item = [&](const char *k, const std::string &v, bool bad = false) {
            o << "<tr><th>" << html(k) << "</th><td" << (bad ? " class=\"fail\"" : "") << ">"
              << html(v) << "</td></tr>\n";
        };
        item("demos", std::to_string(run.demos.size()));
        item("variants", std::to_string(run.variants()));
        item("passed", std::to_string(run.passed()));
        item("failed", std::to_string(run.failed()), run.failed() > 0);
        if (run.expected() > 0)
            item("expected failures (Mesa defects)", std::to_string(run.expected()));
        std::string crashed = std::to_string(run.crashed());
        for (const auto &d : run.demos)
            if (d.crashed()) crashed += (crashed.find(':') == std::string::npos ? ": " : ", ") +
                                        d.name + " (" + d.signal_name + ")";
        item("crashed", crashed, run.crashed() > 0);
        if (run.demo_problems() > run.crashed())
            item("demos failed without finishing",
                 std::to_string(run.demo_problems() - run.crashed()), true);
        item("worst error", w.second ? fixed(w.second->max_error, 2) + "/255 (" + w.first->name +
                                           " " + w.second->variant + ")"
                                     : "-");
        item("total time", time_text(run.total_ms));
        item("backend", run.backend.empty() ? "-" : run.backend);
        item("driver", run.driver.empty() ? run.renderers() : run.driver);
        item("Mesa", run.mesa.empty() ? "-" : run.mesa);
        o << "</table>\n";

        if (!run.ok()) {
            o << "<h2>Failures</h2>\n<ul class=\"failures\">\n";
            for (const auto &d : run.demos) {
                const std::string p = d.problem();
                if (!p.empty())
                    o << "<li><a href=\"#" << html(id_of("d-" + d.name)) << "\">" << html(d.name)
                      << "</a>: <span class=\"fail\">" << html(p) << "</span></li>\n";
                for (const auto &r : d.rows)
                    if (r.counts_as_failure())
                        o << "<li><a href=\"#" << html(id_of("v-" + d.name + "-" + r.stem))
                          << "\">" << html(d.name + " " + r.variant) << "</a>: "
                          << html(r.reason.empty() ? "golden: " + r.golden : r.reason)
                          << "</li>\n";
            }
            o << "</ul>\n";
        }

        // Demos with problems first, and in each demo its failing variants first.
        std::vector<const Demo *> order;
        for (const auto &d : run.demos) order.push_back(&d);
        std::stable_sort(order.begin(), order.end(),
                         [](const Demo *a, const Demo *b) { return !a->ok() && b->ok(); });
        for (const Demo *d : order) {
            o << "<section class=\"demo\" id=\"" << html(id_of("d-" + d->name)) << "\">\n<h2>"
              << html(d->name) << " <span class=\"" << (d->ok() ? "pass" : "fail") << "\">"
              << (d->rows.size() - d->failed_rows() - d->expected_rows()) << "/" << d->rows.size()
              << " pass"
              << (d->expected_rows() ? ", " + plural(d->expected_rows(), "expected failure",
                                                      "expected failures")
                                     : std::string())
              << "</span></h2>\n";
            const std::string p = d->problem();
            if (!p.empty()) o << "<p class=\"problem\">" << html(p) << "</p>\n";
            std::vector<const Row *> rows;
            for (const auto &r : d->rows) rows.push_back(&r);
            std::stable_sort(rows.begin(), rows.end(),
                             [](const Row *a, const Row *b) {
                                 auto rank = [](const Row *r) {
                                     return r->counts_as_failure() ? 0 : r->pass() ? 2 : 1;
                                 };
                                 return rank(a) < rank(b);
                             });
            for (const std::string &stem : d->unreported_stems) row(*d, nullptr, stem);
            for (const Row *r : rows) row(*d, r, r->stem);
            o << "</section>\n";
        }
        o << "<script>" << kScript << "</script>\n</body></html>\n";
    }
};

void write_atomically(const fs::path &path, const std::string &text) {
    const fs::path tmp = path.string() + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        f.close();
        if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
    }
    fs::rename(tmp, path);
}

int cmd_run(const std::vector<std::string> &args) {
    Run run;
    bool have_out = false, have_refs = false;
    std::string expected_list;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) throw UsageError(a + ": needs a value");
            return args[++i];
        };
        if (a == "--out") {
            run.out = value();
            have_out = true;
        } else if (a == "--references") {
            run.references = value();
            have_refs = true;
        } else if (a == "--backend") {
            run.backend = value();
        } else if (a == "--driver") {
            run.driver = value();
        } else if (a == "--mesa") {
            run.mesa = value();
        } else if (a == "--expected-failures") {
            expected_list = value();
        } else if (a == "--total-ms") {
            const std::string v = value();
            run.total_ms = number(v);
            if (std::isnan(run.total_ms) || run.total_ms < 0)
                throw UsageError("--total-ms '" + v + "': expected a number of milliseconds");
        } else if (!a.empty() && a[0] == '-') {
            throw UsageError(a + ": unknown option; valid: --out --references --backend --driver "
                                 "--mesa --total-ms --expected-failures");
        } else {
            Demo d;
            d.name = a;
            run.demos.push_back(d);
        }
    }
    if (!have_out) throw UsageError("run: needs --out DIR");
    if (!have_refs) throw UsageError("run: needs --references DIR");
    if (!fs::is_directory(run.out)) throw UsageError(run.out.string() + ": not a directory");
    if (run.demos.empty()) throw UsageError("run: no demos named");
    for (auto &d : run.demos) {
        const fs::path dir = run.out / d.name;
        read_status(d, dir);
        read_rows(d, dir);
        find_unreported(d, dir);
    }
    if (!expected_list.empty()) mark_known_defects(run, expected_list);
    std::ostringstream mdtext, htmltext;
    write_markdown(run, mdtext);
    Gallery{run, htmltext}.write();
    write_atomically(run.out / "report.md", mdtext.str());
    write_atomically(run.out / "index.html", htmltext.str());
    std::string s = summary_line(run);
    if (!run.backend.empty() || !run.driver.empty())
        s += " (" + run.backend + (run.backend.empty() || run.driver.empty() ? "" : ", ") +
             run.driver + ")";
    if (!std::isnan(run.total_ms)) s += " in " + fixed(run.total_ms, 0) + " ms";
    printf("%s; report: %s, %s\n", s.c_str(), (run.out / "index.html").generic_string().c_str(),
           (run.out / "report.md").generic_string().c_str());
    return run.ok() ? 0 : 1;
}

// ---------------------------------------------------------------------------------------------
// README table from `DEMO --describe`: "name<TAB>title", then "<TAB>option [K]: v1 v2 ...".
std::string readme_table(std::istream &in) {
    std::string t = "| demo | slide | options [key]: values |\n|---|---|---|\n";
    std::string line, name, title, options;
    int n = 0, lineno = 0;
    auto flush = [&] {
        if (name.empty()) return;
        t += "| `" + name + "` | " + md(title) + " | " + (options.empty() ? "-" : options) + " |\n";
        ++n;
    };
    while (std::getline(in, line)) {
        ++lineno;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (trim(line).empty()) continue;
        if (line[0] != '\t') {
            flush();
            const auto tab = line.find('\t');
            if (tab == std::string::npos || tab == 0)
                throw std::runtime_error("describe output line " + std::to_string(lineno) +
                                         ": expected NAME<TAB>TITLE: " + line);
            name = line.substr(0, tab);
            title = trim(line.substr(tab + 1));
            options.clear();
            if (name.find_first_of("`|") != std::string::npos)
                throw std::runtime_error("describe output line " + std::to_string(lineno) +
                                         ": demo name '" + name + "'");
        } else {
            if (name.empty())
                throw std::runtime_error("describe output line " + std::to_string(lineno) +
                                         ": an option before any demo");
            const std::string o = trim(line);
            const auto colon = o.find(':');
            if (colon == std::string::npos)
                throw std::runtime_error("describe output line " + std::to_string(lineno) +
                                         ": expected OPTION [K]: VALUES: " + o);
            // Token values as code, one a word; a number's range ("-1 .. 2 step 0.5;
            // verified 0 1") as the phrase it is.
            const std::string text = trim(o.substr(colon + 1));
            std::string list;
            if (text.find("..") != std::string::npos || text.find(';') != std::string::npos) {
                list = md(text);
            } else {
                std::istringstream values(text);
                std::string v;
                while (values >> v)
                    list += (list.empty() ? "" : ", ") +
                            (v.find_first_of("`|") == std::string::npos ? "`" + v + "`" : md(v));
            }
            options += (options.empty() ? "" : "<br>") + md(trim(o.substr(0, colon))) + ": " + list;
        }
    }
    flush();
    if (n == 0) throw std::runtime_error("no demos in the describe output on stdin");
    return t;
}

int cmd_readme(const std::vector<std::string> &args) {
    std::string path;
    bool check = false;
    for (const auto &a : args) {
        if (a == "--check") check = true;
        else if (!a.empty() && a[0] == '-') throw UsageError(a + ": unknown option; valid: --check");
        else if (path.empty()) path = a;
        else throw UsageError("readme: one README path, got '" + path + "' and '" + a + "'");
    }
    if (path.empty()) throw UsageError("readme: needs the README path");
    const std::string text = read_file(path);
    const std::string begin = "<!-- demos:begin -->", end = "<!-- demos:end -->";
    const auto b = text.find(begin);
    const auto e = text.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b)
        throw std::runtime_error(path + ": no '" + begin + "' ... '" + end +
                                 "' markers around the demo table");
    const auto start = text.find('\n', b);
    if (start == std::string::npos || start > e)
        throw std::runtime_error(path + ": '" + begin + "' must end its line");
    const std::string current = text.substr(start + 1, e - start - 1);
    const std::string wanted = readme_table(std::cin);
    if (current == wanted) {
        printf("%s: the demo table is up to date\n", path.c_str());
        return 0;
    }
    if (check) {
        // The first line that differs, so the message says what is stale.
        std::istringstream have(current), want(wanted);
        std::string h, w;
        int line = 0;
        for (;;) {
            ++line;
            const bool more_h = static_cast<bool>(std::getline(have, h));
            const bool more_w = static_cast<bool>(std::getline(want, w));
            if (!more_h) h = "(end of table)";
            if (!more_w) w = "(end of table)";
            if (h != w || (!more_h && !more_w)) break;
        }
        fprintf(stderr,
                "%s: the demo table is stale (table line %d is '%s', the demos declare '%s'); "
                "run ./gltexlab readme\n",
                path.c_str(), line, h.c_str(), w.c_str());
        return 1;
    }
    write_atomically(path, text.substr(0, start + 1) + wanted + text.substr(e));
    printf("%s: demo table updated\n", path.c_str());
    return 0;
}

} // namespace

int main(int argc, char **argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty() || args[0] == "--help" || args[0] == "-h") {
            fputs("usage: gt_report run --out DIR --references DIR [--backend B] [--driver D] "
                  "[--mesa V] [--total-ms MS] DEMO...\n"
                  "       gt_report readme README.md [--check]   (--describe output on stdin)\n",
                  args.empty() ? stderr : stdout);
            return args.empty() ? 2 : 0;
        }
        const std::vector<std::string> rest(args.begin() + 1, args.end());
        if (args[0] == "run") return cmd_run(rest);
        if (args[0] == "readme") return cmd_readme(rest);
        throw UsageError("'" + args[0] + "': unknown command; valid: run, readme");
    } catch (const UsageError &e) {
        fprintf(stderr, "gt_report: %s\n", e.what());
        return 2;
    } catch (const std::exception &e) {
        fprintf(stderr, "gt_report: %s\n", e.what());
        return 2;
    }
}
