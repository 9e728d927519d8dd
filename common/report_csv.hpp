// out/DEMO/report.csv: one row per variant, appended and flushed as each variant finishes, so
// a demo that crashes leaves the rows it finished. Fields are quoted as RFC 4180 says.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace gt {

class ReportCsv {
  public:
    // Creates (truncates) path and writes the header. Throws naming the file.
    explicit ReportCsv(const std::string &path);
    ~ReportCsv();
    ReportCsv(const ReportCsv &) = delete;
    ReportCsv &operator=(const ReportCsv &) = delete;
    // Throws naming the file if the row cannot be written (a full disk).
    void row(const std::vector<std::string> &fields);

    static const char *header();

  private:
    void write(const std::string &line);
    std::string path_;
    std::FILE *file_ = nullptr;
};

} // namespace gt
