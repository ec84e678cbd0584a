// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dtf::base {

/// A JSON file that cannot be used; what() is one line: the file, the JSON path of the field
/// ("/subMissions/1/demonstrations/3") and the problem.
class JsonFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A JSON value and where it is: its file and its path. Every accessor checks the type and throws a
/// JsonFileError that names both when it is wrong, so readers of the project's files read fields in one
/// line each and still say exactly what is wrong where.
class JsonField {
public:
    /// The document's root, read from `source` (a file name, for messages).
    JsonField(const nlohmann::json& value, std::string source);

    [[noreturn]] void fail(const std::string& problem) const;
    /// "/arena/floor/2", or "/" for the root.
    std::string path() const { return path_.empty() ? "/" : path_; }
    const std::string& source() const { return *source_; }
    const nlohmann::json& raw() const { return value_; }

    bool has(const std::string& key) const { return value_.is_object() && value_.contains(key); }
    /// The field `key` of this object; fails when this is no object or the field is missing.
    JsonField operator[](const std::string& key) const;
    /// The field, or nothing when it is missing.
    std::optional<JsonField> optional(const std::string& key) const;
    /// Element i of this array.
    JsonField operator[](std::size_t i) const;

    bool isString() const { return value_.is_string(); }
    /// Checked accessors: each fails with what it expected.
    std::size_t size() const; ///< an array's length
    void requireObject(const std::string& what) const;
    std::string string() const;
    bool boolean() const;
    double number() const; ///< finite
    double numberIn(double lo, double hi, std::string_view range) const;
    int integerIn(int lo, int hi) const;
    long long integer(long long lo, long long hi) const;
    std::uint64_t unsignedInteger() const;
    /// A string field that may be missing ("" then).
    std::string optionalString(const std::string& key) const;

    /// A number as messages print it (6 significant digits).
    static std::string format(double v);

private:
    JsonField(const nlohmann::json& value, std::string path, std::shared_ptr<const std::string> source);

    const nlohmann::json& value_;
    std::string path_;
    std::shared_ptr<const std::string> source_;
};

/// The format and version of one of the project's versioned JSON files: an object with "format" (which kind
/// of file) and "version", either an integer N or a text "N.M".
struct FormatVersion {
    int major = 0;
    int minor = 0;
};

/// How a format writes its version: an integer (1) or a text "major.minor" ("1.0").
enum class VersionForm { Integer, Text };

/// Checks a document's "format" and "version" with the one rule of every format: this major version or an
/// older one is read (readers fill in what older files lack); a newer one is refused with a message that
/// says so.
FormatVersion checkFormatVersion(const JsonField& root, std::string_view format, int supportedMajor,
                                 VersionForm form = VersionForm::Integer);

/// What a JSON library exception says, without its internal code ("[json.exception.parse_error.101] parse
/// error at line 2 ..." -> "parse error at line 2 ...").
std::string jsonErrorText(const std::exception& e);

/// Parses JSON text, with a one-line error naming `source`, the position and the problem (without the JSON
/// library's internal error codes).
nlohmann::json parseJson(const std::string& text, const std::string& source);
/// Reads and parses a JSON file: "<path>: cannot be read" when it cannot be opened.
nlohmann::json loadJson(const std::string& path);

} // namespace dtf::base
