#include "pipeline/exec/slurm_client.hpp"

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "pipeline/exec/subprocess.hpp"

namespace gs::pipeline {

namespace {

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  std::size_t a = 0;
  while (a < s.size() && s[a] == ' ') ++a;
  return s.substr(a);
}

std::string user_name() {
  if (const passwd* pw = ::getpwuid(::getuid())) return pw->pw_name;
  return std::to_string(::getuid());
}

long to_number(const std::string& part, const std::string& text) {
  if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 9)
    throw InputError(msg("--time ", text,
                         ": expected minutes, minutes:seconds, hours:minutes:seconds, "
                         "days-hours, days-hours:minutes or days-hours:minutes:seconds"));
  return std::stol(part);
}

}  // namespace

long parse_slurm_time(const std::string& text) {
  std::string upper = text;
  for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "UNLIMITED" || upper == "INFINITE") return 0;
  std::string rest = text;
  long days = 0;
  const bool has_days = rest.find('-') != std::string::npos;
  if (has_days) {
    days = to_number(rest.substr(0, rest.find('-')), text);
    rest = rest.substr(rest.find('-') + 1);
  }
  std::vector<long> parts;
  std::stringstream in(rest);
  std::string part;
  while (std::getline(in, part, ':')) parts.push_back(to_number(part, text));
  if (!rest.empty() && rest.back() == ':') to_number("", text);
  long seconds = 0;
  if (has_days) {
    if (parts.empty() || parts.size() > 3) to_number("", text);
    const long h = parts[0], m = parts.size() > 1 ? parts[1] : 0,
               s = parts.size() > 2 ? parts[2] : 0;
    seconds = ((days * 24 + h) * 60 + m) * 60 + s;
  } else if (parts.size() == 1) {
    seconds = parts[0] * 60;
  } else if (parts.size() == 2) {
    seconds = parts[0] * 60 + parts[1];
  } else if (parts.size() == 3) {
    seconds = (parts[0] * 60 + parts[1]) * 60 + parts[2];
  } else {
    to_number("", text);
  }
  if (seconds < 60)
    throw InputError(
        msg("--time ", text, ": ", seconds, " s is below Slurm's smallest limit of one minute"));
  return seconds;
}

long warning_margin(long limit) {
  return std::min(std::clamp(limit / 10, 60L, 300L), limit / 2);
}

bool SlurmJobState::active() const {
  static const std::set<std::string> kOver = {
      "BOOT_FAIL",     "CANCELLED", "COMPLETED", "DEADLINE",     "FAILED", "NODE_FAIL",
      "OUT_OF_MEMORY", "PREEMPTED", "REVOKED",   "SPECIAL_EXIT", "TIMEOUT"};
  return !kOver.count(state);
}

std::string SlurmClient::submit(const std::vector<std::string>& args) const {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = run_process(argv);
  const std::string out = trim(r.out);
  // --parsable prints "id" or "id;cluster".
  const std::string id = out.substr(0, out.find(';'));
  if (!r.ok() || id.empty() || id.find_first_not_of("0123456789_") != std::string::npos)
    throw InputError(msg("sbatch failed (exit ", r.status, "): ",
                         trim(r.err.empty() ? r.out : r.err), "\n  command: ", command_line(argv)));
  return id;
}

std::optional<std::map<std::string, SlurmJobState>> SlurmClient::jobs(std::string* error) const {
  const ProcessResult r = run_process(
      {"squeue", "--noheader", "--states=all", "--user=" + user_name(), "--format=%i|%j|%T|%r"});
  if (!r.ok()) {
    if (error) *error = trim(r.err.empty() ? r.out : r.err);
    return std::nullopt;
  }
  std::map<std::string, SlurmJobState> out;
  std::stringstream in(r.out);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream fields(trim(line));
    SlurmJobState j;
    std::getline(fields, j.id, '|');
    std::getline(fields, j.name, '|');
    std::getline(fields, j.state, '|');
    std::getline(fields, j.reason, '|');
    if (!j.id.empty()) out[j.id] = j;
  }
  return out;
}

bool SlurmClient::start_now(const std::string& id) const {
  return run_process({"scontrol", "update", "JobId=" + id, "StartTime=now"}).ok();
}

bool SlurmClient::cancel(const std::string& id) const {
  return run_process({"scancel", id}).ok();
}

bool slurm_available() {
  return run_process({"sbatch", "--version"}).ok();
}

}  // namespace gs::pipeline
