// out/DEMO/report.csv: one row per variant, appended and flushed to report.csv.part as each
// variant finishes, so a demo that crashes leaves the rows it finished there (the driver shows
// them); finish() renames it to report.csv, so a failed write (a full disk) never replaces
// the report a run before left. Fields are quoted as RFC 4180 says.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace gt {

class ReportCsv {
  public:
    // Starts path + ".part" with the header.
    explicit ReportCsv(const std::string &path);
    ~ReportCsv();
    ReportCsv(const ReportCsv &) = delete;
    ReportCsv &operator=(const ReportCsv &) = delete;
    // After a failed write the rows stop: finish() reports it.
    void row(const std::vector<std::string> &fields);
    // Closes and renames the file to path; "" or "PATH: cannot write: REASON" (then path is
    // left as it was and the partial file removed).
    std::string finish();

    static const char *header();

  private:
    void write(const std::string &line);
    void fail(const char *why);
    std::string path_, part_, error_;
    std::FILE *file_ = nullptr;
};

} // namespace gt
