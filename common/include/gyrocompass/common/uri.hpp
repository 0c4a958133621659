#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gyrocompass/common/text.hpp"

namespace gyrocompass::common {

/// A malformed URI. what() is "URI '<uri>': <reason>"; reason() is the part after the colon, for
/// callers that frame the message their own way ("invalid source URI '...': <reason> (...)").
class UriError : public std::invalid_argument {
 public:
  UriError(std::string_view uri, std::string reason)
      : std::invalid_argument("URI '" + std::string(uri) + "': " + reason),
        reason_(std::move(reason)) {}
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  std::string reason_;
};

/// One `key=value` of a URI's query, as written (not decoded, key case kept).
struct UriOption {
  std::string key;    ///< never empty
  std::string value;  ///< may be empty ("seed="); may hold '=' ("x=a=b" gives "a=b")
  bool operator==(const UriOption&) const = default;
};

/// `scheme://path?key=value&key=value` split into its parts; nothing is decoded or interpreted
/// (percent-escapes, known schemes and keys, duplicate keys are the caller's).
struct UriParts {
  std::string scheme;              ///< lower-case, e.g. "file", "serial", "udp"
  std::string path;                ///< after "://" up to the first '?', verbatim; may be empty
  bool has_query = false;          ///< a '?' was written (the options may still be none: "sim://?")
  std::vector<UriOption> options;  ///< the query's options in the order written
};

namespace detail {

/// RFC 3986: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ).
inline bool valid_uri_scheme(std::string_view scheme) noexcept {
  for (std::size_t i = 0; i < scheme.size(); ++i) {
    const char c = scheme[i];
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    const bool other = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
    if (!alpha && (i == 0 || !other)) return false;
  }
  return true;
}

}  // namespace detail

/// Splits `uri` at the first "://" and the first '?' after it, and the query at '&' and each
/// option's first '='. Throws UriError naming the URI and what is wrong: "missing '://'",
/// "empty scheme", "scheme '1x' is malformed", "empty option (stray '&')", "option 'k' has no
/// '=' (write key=value)", "option '=1' has an empty key".
[[nodiscard]] inline UriParts split_uri(std::string_view uri) {
  constexpr std::string_view kSeparator = "://";
  const auto separator = uri.find(kSeparator);
  if (separator == std::string_view::npos) throw UriError(uri, "missing '://'");
  const std::string_view scheme = uri.substr(0, separator);
  if (scheme.empty()) throw UriError(uri, "empty scheme");
  if (!detail::valid_uri_scheme(scheme)) {
    throw UriError(uri, "scheme '" + std::string(scheme) + "' is malformed");
  }

  UriParts parts;
  parts.scheme = lower_case(scheme);
  const std::string_view rest = uri.substr(separator + kSeparator.size());
  const auto question = rest.find('?');
  parts.path = std::string(rest.substr(0, question));
  if (question == std::string_view::npos) return parts;
  parts.has_query = true;
  std::string_view query = rest.substr(question + 1);
  while (!query.empty()) {
    const auto amp = query.find('&');
    const std::string_view item = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    if (item.empty()) throw UriError(uri, "empty option (stray '&')");
    const auto equals = item.find('=');
    if (equals == std::string_view::npos) {
      throw UriError(uri, "option '" + std::string(item) + "' has no '=' (write key=value)");
    }
    if (equals == 0) throw UriError(uri, "option '" + std::string(item) + "' has an empty key");
    parts.options.push_back(
        {std::string(item.substr(0, equals)), std::string(item.substr(equals + 1))});
    if (amp != std::string_view::npos && query.empty()) {
      throw UriError(uri, "empty option (stray '&')");
    }
  }
  return parts;
}

}  // namespace gyrocompass::common
