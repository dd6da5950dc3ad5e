#include "spec_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace wecopt::opt {

namespace {

std::string format_errors(const std::vector<FieldError>& errors) {
  std::ostringstream out;
  out << "invalid study:";
  for (const auto& e : errors) out << "\n  " << (e.field.empty() ? "/" : e.field) << ": " << e.message;
  return out.str();
}

std::string range_text(double lo, double hi) {
  std::ostringstream out;
  out << "[" << lo << ", " << hi << "]";
  return out.str();
}

}  // namespace

StudyError::StudyError(std::vector<FieldError> errors)
    : std::runtime_error(format_errors(errors)), errors_(std::move(errors)) {}

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string join_alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += (i + 1 == names.size()) ? " or " : ", ";
    out += names[i];
  }
  return out;
}

SpecReader::SpecReader(const nlohmann::json& object, std::string path, std::vector<FieldError>& errors)
    : obj_(object), path_(std::move(path)), errors_(errors) {
  if (!obj_.is_object()) errors_.push_back({path_, "must be a JSON object"});
}

bool SpecReader::has(const std::string& key) const { return obj_.is_object() && obj_.contains(key); }

const nlohmann::json* SpecReader::raw(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return nullptr;
  return &obj_.at(key);
}

void SpecReader::fail(const std::string& key, const std::string& message) {
  errors_.push_back({key.empty() ? path_ : child(key), message});
}

double SpecReader::number(const std::string& key, std::optional<double> fallback, double lo, double hi) {
  const auto* v = raw(key);
  if (!v) {
    if (!fallback) fail(key, "is required: a number in " + range_text(lo, hi));
    return fallback.value_or(lo);
  }
  if (!v->is_number() || !std::isfinite(v->get<double>())) {
    fail(key, "must be a number in " + range_text(lo, hi));
    return fallback.value_or(lo);
  }
  const double x = v->get<double>();
  if (x < lo || x > hi) fail(key, "is " + v->dump() + ", allowed range " + range_text(lo, hi));
  return x;
}

std::optional<double> SpecReader::optional_number(const std::string& key, double lo, double hi) {
  if (!has(key)) {
    read_.insert(key);
    return std::nullopt;
  }
  return number(key, std::nullopt, lo, hi);
}

long SpecReader::integer(const std::string& key, std::optional<long> fallback, long lo, long hi) {
  const auto* v = raw(key);
  const std::string range = "an integer in " + range_text(double(lo), double(hi));
  if (!v) {
    if (!fallback) fail(key, "is required: " + range);
    return fallback.value_or(lo);
  }
  if (!v->is_number_integer()) {
    fail(key, "must be " + range);
    return fallback.value_or(lo);
  }
  const long x = v->get<long>();
  if (x < lo || x > hi) fail(key, "is " + v->dump() + ", allowed: " + range);
  return x;
}

std::string SpecReader::string(const std::string& key, std::optional<std::string> fallback,
                               const std::vector<std::string>& allowed) {
  const auto* v = raw(key);
  const std::string choices = allowed.empty() ? "a non-empty string" : "one of " + join_alternatives(allowed);
  if (!v) {
    if (!fallback) fail(key, "is required: " + choices);
    return fallback.value_or("");
  }
  if (!v->is_string() || v->get<std::string>().empty()) {
    fail(key, "must be " + choices);
    return fallback.value_or("");
  }
  std::string s = v->get<std::string>();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    fail(key, "is \"" + s + "\", allowed: " + choices);
  return s;
}

std::vector<double> SpecReader::numbers(const std::string& key, std::size_t min_count, std::size_t max_count) {
  const auto* v = raw(key);
  const std::string what = "an array of " + std::to_string(min_count) + " to " + std::to_string(max_count) +
                           " numbers";
  if (!v) {
    fail(key, "is required: " + what);
    return {};
  }
  if (!v->is_array() || v->size() < min_count || v->size() > max_count) {
    fail(key, "must be " + what);
    return {};
  }
  std::vector<double> out;
  for (const auto& e : *v) {
    if (!e.is_number()) {
      fail(key, "must be " + what);
      return {};
    }
    out.push_back(e.get<double>());
  }
  return out;
}

void SpecReader::object(const std::string& key, bool required, const std::function<void(SpecReader&)>& visit) {
  const auto* v = raw(key);
  if (!v) {
    if (required) fail(key, "is required: a JSON object");
    return;
  }
  SpecReader sub(*v, child(key), errors_);
  if (!v->is_object()) return;
  visit(sub);
  sub.finish();
}

void SpecReader::array(const std::string& key, bool required, std::size_t min_count,
                       const std::function<void(SpecReader&, std::size_t)>& visit) {
  const auto* v = raw(key);
  if (!v) {
    if (required) fail(key, "is required: an array of at least " + std::to_string(min_count) + " objects");
    return;
  }
  if (!v->is_array() || v->size() < min_count) {
    fail(key, "must be an array of at least " + std::to_string(min_count) + " objects");
    return;
  }
  for (std::size_t i = 0; i < v->size(); ++i) {
    SpecReader sub((*v)[i], child(key) + "/" + std::to_string(i), errors_);
    if (!(*v)[i].is_object()) continue;
    visit(sub, i);
    sub.finish();
  }
}

void SpecReader::finish() {
  if (!obj_.is_object()) return;
  for (const auto& [key, value] : obj_.items())
    if (!read_.count(key)) fail(key, "is not a known field here");
}

}  // namespace wecopt::opt
