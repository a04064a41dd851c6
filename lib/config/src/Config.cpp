// SPDX-License-Identifier: MIT
#include "kestrel/config/Config.hpp"

#include <algorithm>
#include <fstream>

namespace kestrel::config {

    namespace {

        std::string join_path(const std::string& parent, std::string_view key) {
            return parent.empty() ? std::string(key) : parent + "." + std::string(key);
        }

        // what a yaml-cpp mark says about where a parse failed
        std::string describe_mark(const YAML::Mark& mark) {
            return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1);
        }

    }  // namespace

    Error::Error(std::string file, std::string key_path, std::string problem)
        : std::runtime_error((file.empty() ? std::string("<config>") : file) +
                             (key_path.empty() ? std::string() : ": " + key_path) + ": " + problem),
          file_(std::move(file)),
          key_path_(std::move(key_path)),
          problem_(std::move(problem)) {}

    namespace {

        std::string describe_key(const YAML::Node& key) {
            switch (key.Type()) {
                case YAML::NodeType::Map:
                    return "a mapping";
                case YAML::NodeType::Sequence:
                    return "a sequence";
                default:
                    return "nothing";
            }
        }

        // the rules yaml-cpp does not check: keys are plain scalars given once, nesting and alias expansion bounded
        void check_tree(
            const YAML::Node& node, const std::string& path, const std::string& source, int depth, std::size_t& nodes) {
            if (++nodes > MAX_NODES) {
                throw Error(source,
                            path,
                            "the document expands to more than " + std::to_string(MAX_NODES) +
                                " nodes (aliases repeating large parts?)");
            }
            if (depth > MAX_DEPTH) {
                throw Error(source, path, "nested deeper than " + std::to_string(MAX_DEPTH) + " levels");
            }
            if (node.IsMap()) {
                std::map<std::string, int, std::less<>> lines;
                for (const auto& kv : node) {
                    if (!kv.first.IsScalar()) {
                        throw Error(source,
                                    path,
                                    "at " + describe_mark(kv.first.Mark()) + ": a key must be a plain name, got " +
                                        describe_key(kv.first));
                    }
                    const std::string& key  = kv.first.Scalar();
                    const std::string child = join_path(path, key);
                    const int line          = kv.first.Mark().line + 1;
                    if (const auto [it, added] = lines.emplace(key, line); !added) {
                        throw Error(source,
                                    child,
                                    "given twice (lines " + std::to_string(it->second) + " and " +
                                        std::to_string(line) + "); each key may appear once");
                    }
                    check_tree(kv.second, child, source, depth + 1, nodes);
                }
            } else if (node.IsSequence()) {
                std::size_t i = 0;
                for (const auto& e : node) {
                    check_tree(e, path + "[" + std::to_string(i++) + "]", source, depth + 1, nodes);
                }
            }
        }

        bool all_digits(std::string_view s) {
            return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
        }

    }  // namespace

    bool is_decimal_integer(std::string_view text) {
        if (text.starts_with('-')) {
            text.remove_prefix(1);
        }
        return all_digits(text) && (text.size() == 1 || text.front() != '0');
    }

    bool is_decimal_number(std::string_view text) {
        if (text.starts_with('-')) {
            text.remove_prefix(1);
        }
        // mantissa: digits with an optional fraction, or a fraction alone; then an optional exponent
        const std::size_t e       = text.find_first_of("eE");
        std::string_view mantissa = text.substr(0, e);
        if (e != std::string_view::npos) {
            std::string_view exponent = text.substr(e + 1);
            if (exponent.starts_with('-') || exponent.starts_with('+')) {
                exponent.remove_prefix(1);
            }
            if (!all_digits(exponent)) {
                return false;
            }
        }
        const std::size_t dot        = mantissa.find('.');
        const std::string_view whole = mantissa.substr(0, dot);
        if (dot != std::string_view::npos) {
            const std::string_view fraction = mantissa.substr(dot + 1);
            if (!(fraction.empty() || all_digits(fraction)) || (whole.empty() && fraction.empty())) {
                return false;
            }
            if (whole.empty()) {
                return true;
            }
        }
        return all_digits(whole) && (whole.size() == 1 || whole.front() != '0');
    }

    std::string read_text(const std::filesystem::path& file, std::size_t max_bytes) {
        std::error_code error;
        const auto status = std::filesystem::status(file, error);
        if (status.type() == std::filesystem::file_type::not_found) {
            throw Error(file.string(), "", "no such file");
        }
        if (status.type() == std::filesystem::file_type::directory) {
            throw Error(file.string(), "", "is a directory, expected a YAML file");
        }
        if (status.type() != std::filesystem::file_type::regular) {
            throw Error(file.string(), "", "is not a regular file" + (error ? " (" + error.message() + ")" : ""));
        }
        const auto size = std::filesystem::file_size(file, error);
        if (error) {
            throw Error(file.string(), "", "cannot read its size: " + error.message());
        }
        if (size > max_bytes) {
            throw Error(file.string(),
                        "",
                        "is " + std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
                            " this file may hold");
        }
        std::ifstream in(file, std::ios::binary);
        if (!in) {
            throw Error(file.string(), "", "cannot open the file");
        }
        // read at most max_bytes even if the file grows meanwhile
        std::string text(static_cast<std::size_t>(size), '\0');
        in.read(text.data(), static_cast<std::streamsize>(text.size()));
        text.resize(static_cast<std::size_t>(in.gcount()));
        if (in.bad()) {
            throw Error(file.string(), "", "cannot read the file");
        }
        return text;
    }

    Document Document::from_string(std::string_view yaml, std::string source) {
        if (yaml.size() > MAX_FILE_BYTES) {
            throw Error(source,
                        "",
                        "is " + std::to_string(yaml.size()) + " bytes, more than the " +
                            std::to_string(MAX_FILE_BYTES) + " a configuration may hold");
        }
        Document doc;
        YAML::Node node;
        try {
            node = YAML::Load(std::string(yaml));
        } catch (const YAML::Exception& e) {
            throw Error(source, "", "YAML parse error at " + describe_mark(e.mark) + ": " + e.msg);
        } catch (const std::bad_alloc&) {
            throw Error(source, "", "too large to parse (out of memory)");
        }
        // an empty file is an empty mapping (whose missing keys the reader reports); else the top must be a mapping
        if (node.IsNull()) {
            node = YAML::Node(YAML::NodeType::Map);
        }
        if (!node.IsMap()) {
            throw Error(source, "", "expected a mapping of keys at the top level");
        }
        guarded(source, [&] {
            std::size_t nodes = 0;
            check_tree(node, "", source, 0, nodes);
            doc.root_ = node;
            doc.record(node, "", source);
        });
        doc.first_source_ = std::move(source);
        return doc;
    }

    Document Document::partial_from_string(std::string_view yaml, std::string source) {
        Document doc  = from_string(yaml, std::move(source));
        doc.complete_ = false;
        return doc;
    }

    Document Document::from_file(const std::filesystem::path& file) {
        Document doc = from_string(read_text(file), file.string());
        doc.files_.push_back(file);
        return doc;
    }

    Document Document::layered(const std::vector<std::filesystem::path>& files) {
        if (files.empty()) {
            throw Error("", "", "no configuration files given");
        }
        Document doc = from_file(files.front());
        for (std::size_t i = 1; i < files.size(); ++i) {
            if (std::error_code error; std::filesystem::exists(files[i], error)) {
                doc.merge(from_file(files[i]));
            }
        }
        return doc;
    }

    void Document::merge(const Document& over) {
        // each key of `over` takes the source recorded for it there
        guarded(over.first_source_, [&] {
            for (const auto& kv : over.root_) {
                const std::string key = kv.first.Scalar();
                root_[key]            = merge_nodes(root_[key], kv.second, key, over.origin(key), *this);
            }
        });
        for (const auto& [path, source] : over.origins_) {
            if (!path.empty() && !origins_.contains(path)) {
                origins_[path] = source;
            }
        }
        files_.insert(files_.end(), over.files_.begin(), over.files_.end());
    }

    YAML::Node Document::merge_nodes(const YAML::Node& base,
                                     const YAML::Node& over,
                                     const std::string& path,
                                     const std::string& source,
                                     Document& into) {
        // mappings merge key by key, everything else replaces
        if (base && base.IsMap() && over.IsMap()) {
            YAML::Node merged = YAML::Clone(base);
            for (const auto& kv : over) {
                const std::string key   = kv.first.Scalar();
                const std::string child = join_path(path, key);
                merged[key]             = merge_nodes(base[key], kv.second, child, source, into);
            }
            return merged;
        }
        // forget what the replaced subtree recorded, then record the new one
        const std::string prefix = path + ".";
        for (auto it = into.origins_.lower_bound(prefix); it != into.origins_.end() && it->first.starts_with(prefix);) {
            it = into.origins_.erase(it);
        }
        into.record(over, path, source);
        return YAML::Clone(over);
    }

    void Document::record(const YAML::Node& node, const std::string& path, const std::string& source) {
        if (!path.empty()) {
            origins_[path] = source;
        }
        if (node.IsMap()) {
            for (const auto& kv : node) {
                record(kv.second, join_path(path, kv.first.Scalar()), source);
            }
        }
    }

    std::string Document::origin(std::string_view key_path) const {
        // the closest ancestor that has a recorded source
        std::string path(key_path);
        while (!path.empty()) {
            if (auto it = origins_.find(path); it != origins_.end()) {
                return it->second;
            }
            const auto cut = path.find_last_of(".[");
            if (cut == std::string::npos) {
                break;
            }
            path.resize(cut);
        }
        return first_source_;
    }

    Reader::Reader(const Document& document, const YAML::Node& node, std::string path)
        : document_(&document), node_(node), path_(std::move(path)) {
        if (!node_ || !node_.IsMap()) {
            fail_at(path_, "expected a mapping of keys, got " + describe(node_));
        }
    }

    YAML::Node Reader::take(std::string_view key, const std::string& expected, bool required) {
        taken_.emplace(key);
        const std::string k(key);
        // yaml-cpp's const operator[] does not insert
        const YAML::Node& map = node_;
        YAML::Node n          = map[k];
        if (!n) {
            if (required && document_->complete()) {
                fail_at(child_path(key), "missing; expected " + expected + misspelt(key));
            }
            return YAML::Node(YAML::NodeType::Undefined);
        }
        if (n.IsNull()) {
            fail_at(child_path(key), "no value; expected " + expected);
        }
        return n;
    }

    std::string Reader::misspelt(std::string_view key) const {
        // a key of the mapping a letter or two away from the missing one: the typo behind the missing key
        const auto distance = [](std::string_view a, std::string_view b) {
            std::vector<std::size_t> row(b.size() + 1);
            for (std::size_t j = 0; j <= b.size(); ++j) {
                row[j] = j;
            }
            for (std::size_t i = 1; i <= a.size(); ++i) {
                std::size_t diagonal = row[0];
                row[0]               = i;
                for (std::size_t j = 1; j <= b.size(); ++j) {
                    const std::size_t up = row[j];
                    row[j]   = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0U : 1U)});
                    diagonal = up;
                }
            }
            return row[b.size()];
        };
        for (const auto& kv : node_) {
            const std::string& given = kv.first.Scalar();
            if (given.size() <= 64 && key.size() <= 64 && !taken_.contains(given) && distance(given, key) <= 2) {
                return " ('" + given + "' is given: a misspelling?)";
            }
        }
        return "";
    }

    Reader& Reader::section(std::string_view key, const std::function<void(Reader&)>& read_section) {
        if (YAML::Node n = take(key, "a mapping", true)) {
            Reader sub(*document_, n, child_path(key));
            read_section(sub);
            sub.finish();
        }
        return *this;
    }

    bool Reader::has(std::string_view key) const {
        if (!node_ || !node_.IsMap()) {
            return false;
        }
        const YAML::Node& map = node_;
        const YAML::Node n    = map[std::string(key)];
        return static_cast<bool>(n);
    }

    std::vector<std::string> Reader::keys() const {
        std::vector<std::string> out;
        if (node_ && node_.IsMap()) {
            for (const auto& kv : node_) {
                out.push_back(kv.first.Scalar());
            }
        }
        return out;
    }

    void Reader::finish() const {
        for (const std::string& key : keys()) {
            if (!taken_.contains(key)) {
                std::string known;
                for (const std::string& k : taken_) {
                    known += (known.empty() ? "" : ", ") + k;
                }
                // NOLINTNEXTLINE(performance-inefficient-string-concatenation): the error path, run once
                fail_at(child_path(key), "unknown key '" + key + "' (known keys: " + known + ")");
            }
        }
    }

    std::string Reader::child_path(std::string_view key) const {
        return join_path(path_, key);
    }

    void Reader::fail(std::string_view key, std::string_view problem) const {
        fail_at(child_path(key), problem);
    }

    void Reader::fail(std::string_view problem) const {
        fail_at(path_, problem);
    }

    void Reader::fail_at(const std::string& path, std::string_view problem) const {
        throw Error(document_->origin(path), path, std::string(problem));
    }

    std::string Reader::describe(const YAML::Node& n) {
        switch (n.Type()) {
            case YAML::NodeType::Map:
                return "a mapping";
            case YAML::NodeType::Sequence:
                return "a sequence of " + std::to_string(n.size());
            case YAML::NodeType::Scalar:
                return "'" + n.Scalar() + "'";
            case YAML::NodeType::Null:
                return "nothing";
            default:
                return "an undefined value";
        }
    }

    std::string Reader::scalar(const YAML::Node& n, const std::string& path, std::string_view expected) const {
        if (!n.IsScalar()) {
            fail_at(path, "expected " + std::string(expected) + ", got " + describe(n));
        }
        return n.Scalar();
    }

    void Reader::decode(const YAML::Node& n, const std::string& path, bool& value, std::string_view /*unit*/) const {
        const std::string text = scalar(n, path, "true or false");
        if (text == "true" || text == "True" || text == "yes" || text == "on") {
            value = true;
        } else if (text == "false" || text == "False" || text == "no" || text == "off") {
            value = false;
        } else {
            fail_at(path, "expected true or false, got '" + text + "'");
        }
    }

    void Reader::decode(const YAML::Node& n, const std::string& path, double& value, std::string_view unit) const {
        const std::string text = scalar(n, path, "a number" + unit_suffix(unit));
        // decimal only: no hex floats, no YAML .inf/.nan, no leading zeros; values are finite
        std::size_t used = 0;
        double v         = 0.0;
        if (is_decimal_number(text)) {
            try {
                v = std::stod(text, &used);
            } catch (const std::exception&) {
                used = 0;
            }
        }
        if (used != text.size() || text.empty() || !std::isfinite(v)) {
            fail_at(path, "expected a finite decimal number" + unit_suffix(unit) + ", got '" + text + "'");
        }
        value = v;
    }

    long long Reader::decode_integer(const YAML::Node& n,
                                     const std::string& path,
                                     long long min,
                                     unsigned long long max,
                                     std::string_view unit) const {
        const std::string text = scalar(n, path, "an integer" + unit_suffix(unit));
        if (!is_decimal_integer(text)) {
            fail_at(path,
                    "expected a decimal integer" + unit_suffix(unit) +
                        " (digits with an optional '-', no leading zero, '+' or base prefix), got '" + text + "'");
        }
        long long v = 0;
        try {
            v = std::stoll(text, nullptr, 10);
        } catch (const std::exception&) {
            fail_at(path, "expected an integer that fits its type, got " + text);
        }
        if (v < min || (v > 0 && static_cast<unsigned long long>(v) > max)) {
            fail_at(path, "expected an integer that fits its type, got " + text);
        }
        return v;
    }

    unsigned long long Reader::decode_unsigned(const YAML::Node& n,
                                               const std::string& path,
                                               unsigned long long max,
                                               std::string_view unit) const {
        const std::string text = scalar(n, path, "an integer" + unit_suffix(unit));
        if (!is_decimal_integer(text) || text.starts_with('-')) {
            fail_at(path,
                    "expected a non-negative decimal integer" + unit_suffix(unit) +
                        " (digits, no leading zero, sign or base prefix), got '" + text + "'");
        }
        unsigned long long v = 0;
        try {
            v = std::stoull(text, nullptr, 10);
        } catch (const std::exception&) {
            fail_at(path, "expected an integer that fits its type, got " + text);
        }
        if (v > max) {
            fail_at(path, "expected an integer that fits its type, got " + text);
        }
        return v;
    }

    void Reader::decode(const YAML::Node& n,
                        const std::string& path,
                        std::string& value,
                        std::string_view /*unit*/) const {
        value = scalar(n, path, "a string");
    }

}  // namespace kestrel::config
