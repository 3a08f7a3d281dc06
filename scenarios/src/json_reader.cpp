#include "json_reader.hpp"

#include <cmath>

#include "parkstack/scenarios/validate.hpp"

namespace parkstack::scenarios::detail {

namespace {
std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

}  // namespace

void JsonField::expect_object(std::initializer_list<const char*> allowed) const {
  expect_object(std::vector<std::string_view>(allowed.begin(), allowed.end()));
}

void JsonField::expect_object(const std::vector<std::string_view>& allowed) const {
  if (!value_.is_object()) fail(std::string("must be an object, not ") + value_.type_name());
  for (const auto& [key, unused] : value_.items()) {
    bool known = false;
    for (const auto a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw core::InputError(where_, pointer_ + "/" + escape_pointer_token(key),
                             "unknown key (allowed here: " + list + ")");
    }
  }
}

JsonField JsonField::operator[](const char* key) const {
  if (!value_.is_object()) fail(std::string("must be an object, not ") + value_.type_name());
  const auto it = value_.find(key);
  const std::string child = pointer_ + "/" + escape_pointer_token(key);
  if (it == value_.end()) throw core::InputError(where_, child, "is required but missing");
  return JsonField(*it, child, where_);
}

std::size_t JsonField::array_size() const {
  if (!value_.is_array()) fail(std::string("must be an array, not ") + value_.type_name());
  return value_.size();
}

JsonField JsonField::operator[](std::size_t index) const {
  return JsonField(value_.at(index), pointer_ + "/" + std::to_string(index), where_);
}

double JsonField::number() const {
  if (!value_.is_number()) fail(std::string("must be a number, not ") + value_.type_name());
  const double v = value_.get<double>();
  if (!std::isfinite(v)) fail("must be a finite number");
  if (std::abs(v) > kMaxCoordinate) fail("magnitude above 1e6 (recentre the scenario)");
  return v;
}

double JsonField::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("must be positive, got " + value_.dump());
  return v;
}

double JsonField::non_negative() const {
  const double v = number();
  if (v < 0.0) fail("must not be negative, got " + value_.dump());
  return v;
}

std::string JsonField::string() const {
  if (!value_.is_string()) fail(std::string("must be a string, not ") + value_.type_name());
  return value_.get<std::string>();
}

std::uint64_t JsonField::unsigned_integer() const {
  if (!value_.is_number_unsigned())
    fail("must be a non-negative integer, got " + value_.dump().substr(0, 40));
  return value_.get<std::uint64_t>();
}

Eigen::Vector2d JsonField::point() const {
  if (array_size() != 2) fail("must be a point [x, y]");
  return {(*this)[std::size_t{0}].number(), (*this)[std::size_t{1}].number()};
}

core::Pose JsonField::pose() const {
  expect_object({"x", "y", "heading"});
  return {(*this)["x"].number(), (*this)["y"].number(), (*this)["heading"].heading()};
}

double JsonField::heading() const {
  const double v = number();
  // A heading of 90 is meant as degrees far more often than as 14 full turns and a bit.
  if (std::abs(v) > kMaxHeadingRad)
    fail("is " + value_.dump() + ", which looks like degrees: headings are in radians (90 degrees is 1.5708)");
  return v;
}

}  // namespace parkstack::scenarios::detail
