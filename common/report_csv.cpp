#include "report_csv.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace gt {

const char *ReportCsv::header() {
    return "demo,variant,backend,renderer,result,max_error,mean_error,psnr_db,outside,golden,"
           "render_ms,reference_ms,verify_ms,stem,reason";
}

ReportCsv::ReportCsv(const std::string &path) : path_(path) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_)
        throw std::runtime_error(path + ": cannot write the report: " + std::strerror(errno));
    write(std::string(header()) + "\n");
}

ReportCsv::~ReportCsv() {
    if (file_) std::fclose(file_);
}

static std::string quoted(const std::string &field) {
    if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
    std::string q = "\"";
    for (char c : field)
        q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
    return q + "\"";
}

void ReportCsv::row(const std::vector<std::string> &fields) {
    std::string line;
    for (size_t k = 0; k < fields.size(); ++k)
        line += (k ? "," : "") + quoted(fields[k]);
    write(line + "\n");
}

void ReportCsv::write(const std::string &line) {
    errno = 0;
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
        throw std::runtime_error(
            path_ + ": cannot write the report: " + (errno ? std::strerror(errno) : "short write"));
}

} // namespace gt
