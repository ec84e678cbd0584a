// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "base/JsonFile.h"

#include "base/ReadFile.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace dtf::base {

JsonField::JsonField(const nlohmann::json& value, std::string source)
    : JsonField(value, "", std::make_shared<const std::string>(std::move(source))) {
}

JsonField::JsonField(const nlohmann::json& value, std::string path, std::shared_ptr<const std::string> source)
    : value_(value), path_(std::move(path)), source_(std::move(source)) {
}

void JsonField::fail(const std::string& problem) const {
    throw JsonFileError(*source_ + ": " + path() + ": " + problem);
}

void JsonField::requireObject(const std::string& what) const {
    if (!value_.is_object()) {
        fail(what);
    }
}

JsonField JsonField::operator[](const std::string& key) const {
    requireObject("must be an object");
    if (!value_.contains(key)) {
        JsonField(value_, path_ + "/" + key, source_).fail("missing");
    }
    return JsonField(value_.at(key), path_ + "/" + key, source_);
}

std::optional<JsonField> JsonField::optional(const std::string& key) const {
    if (!has(key)) {
        return std::nullopt;
    }
    return (*this)[key];
}

JsonField JsonField::operator[](std::size_t i) const {
    return JsonField(value_.at(i), path_ + "/" + std::to_string(i), source_);
}

std::size_t JsonField::size() const {
    if (!value_.is_array()) {
        fail("must be an array");
    }
    return value_.size();
}

std::string JsonField::string() const {
    if (!value_.is_string()) {
        fail("must be a string");
    }
    return value_.get<std::string>();
}

bool JsonField::boolean() const {
    if (!value_.is_boolean()) {
        fail("must be true or false");
    }
    return value_.get<bool>();
}

double JsonField::number() const {
    if (!value_.is_number()) {
        fail("must be a number");
    }
    const double v = value_.get<double>();
    if (!std::isfinite(v)) {
        fail("must be a finite number");
    }
    return v;
}

double JsonField::numberIn(double lo, double hi, std::string_view range) const {
    const double v = number();
    if (v < lo || v > hi) {
        fail("must be in " + std::string(range) + ", not " + format(v));
    }
    return v;
}

int JsonField::integerIn(int lo, int hi) const {
    return static_cast<int>(integer(lo, hi));
}

long long JsonField::integer(long long lo, long long hi) const {
    const double v = number();
    if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
        fail("must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not " +
             format(v));
    }
    return value_.is_number_integer() ? value_.get<long long>() : static_cast<long long>(v);
}

std::uint64_t JsonField::unsignedInteger() const {
    if (!value_.is_number_unsigned() && !(value_.is_number_integer() && value_.get<long long>() >= 0)) {
        fail("must be a whole number of 0 or more");
    }
    return value_.get<std::uint64_t>();
}

std::string JsonField::optionalString(const std::string& key) const {
    return has(key) ? (*this)[key].string() : "";
}

std::string JsonField::format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string jsonErrorText(const std::exception& e) {
    std::string what = e.what();
    if (what.rfind("[json.exception.", 0) == 0) {
        if (const auto end = what.find("] "); end != std::string::npos) {
            what = what.substr(end + 2);
        }
    }
    return what;
}

nlohmann::json parseJson(const std::string& text, const std::string& source) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw JsonFileError(source + ": not valid JSON (" + jsonErrorText(e) + ")");
    }
}

FormatVersion checkFormatVersion(const JsonField& root, std::string_view format, int supportedMajor,
                                 VersionForm form) {
    root.requireObject("not a " + std::string(format) + " file (expected a JSON object)");
    if (const std::string f = root["format"].string(); f != format) {
        root["format"].fail("must be \"" + std::string(format) + "\", not \"" + f + "\"");
    }
    const JsonField version = root["version"];
    FormatVersion v;
    if (form == VersionForm::Integer) {
        if (!version.raw().is_number_integer()) {
            version.fail("must be a whole number such as 1");
        }
        v.major = static_cast<int>(version.integer(1, std::numeric_limits<int>::max()));
    } else {
        const std::string s = version.string();
        char dot = 0;
        std::istringstream in(s);
        if (!(in >> v.major >> dot >> v.minor) || dot != '.' || !in.eof() || v.major < 1 || v.minor < 0) {
            version.fail("must be a version \"major.minor\" such as \"1.0\", not \"" + s + "\"");
        }
    }
    if (v.major > supportedMajor) {
        version.fail("version " + version.raw().dump() + " is newer than this program reads (" +
                     std::to_string(supportedMajor) + " and older): update DTF Studio");
    }
    return v;
}

nlohmann::json loadJson(const std::string& path) {
    const std::optional<std::string> text = readFile(path);
    if (!text) {
        throw JsonFileError(path + ": cannot be read");
    }
    return parseJson(*text, path);
}

} // namespace dtf::base
