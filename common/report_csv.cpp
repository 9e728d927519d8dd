#include "report_csv.hpp"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace gt {

const char *ReportCsv::header() {
    return "demo,variant,backend,renderer,result,max_error,mean_error,psnr_db,outside,golden,"
           "render_ms,reference_ms,verify_ms,stem,reason";
}

ReportCsv::ReportCsv(const std::string &path) : path_(path), part_(path + ".part") {
    file_ = std::fopen(part_.c_str(), "w");
    if (!file_) fail(std::strerror(errno));
    write(std::string(header()) + "\n");
}

ReportCsv::~ReportCsv() {
    if (file_) std::fclose(file_); // not finished (the demo failed): the rows stay in .part
}

void ReportCsv::fail(const char *why) {
    if (error_.empty()) error_ = path_ + ": cannot write: " + why;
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
    if (!file_ || !error_.empty()) return;
    errno = 0;
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
        fail(errno ? std::strerror(errno) : "short write");
}

std::string ReportCsv::finish() {
    if (file_) {
        errno = 0;
        if (std::fflush(file_) != 0 || fsync(fileno(file_)) != 0) fail(std::strerror(errno));
        if (std::fclose(file_) != 0) fail(std::strerror(errno));
        file_ = nullptr;
    }
    if (error_.empty() && std::rename(part_.c_str(), path_.c_str()) != 0)
        fail(std::strerror(errno));
    if (!error_.empty()) std::remove(part_.c_str());
    return error_;
}

} // namespace gt
