#pragma once
// Typed, checked access to a parsed JSON document. Each accessor knows its JSON
// pointer, so an error names the exact field.
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::scenarios::detail {

class JsonField {
 public:
  JsonField(const nlohmann::json& value, std::string pointer, const std::string& where)
      : value_(value), pointer_(std::move(pointer)), where_(where) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw core::InputError(where_, pointer_, problem);
  }

  const nlohmann::json& raw() const { return value_; }
  const std::string& pointer() const { return pointer_; }

  /// Requires an object whose keys are all in `allowed`.
  void expect_object(std::initializer_list<const char*> allowed) const;
  void expect_object(const std::vector<std::string_view>& allowed) const;
  bool has(const char* key) const { return value_.contains(key); }
  JsonField operator[](const char* key) const;  // required member
  JsonField operator[](std::size_t index) const;
  std::size_t array_size() const;  // requires an array

  double number() const;  // finite, |v| <= kMaxCoordinate
  double positive() const;
  double non_negative() const;
  std::string string() const;
  std::uint64_t unsigned_integer() const;
  Eigen::Vector2d point() const;  // [x, y]
  core::Pose pose() const;        // {x, y, heading}
  double heading() const;         // a number of radians, at most kMaxHeadingRad in magnitude

 private:
  const nlohmann::json& value_;
  std::string pointer_;
  const std::string& where_;
};

}  // namespace parkstack::scenarios::detail
