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

    Document Document::from_string(std::string_view yaml, std::string source) {
        Document doc;
        YAML::Node node;
        try {
            node = YAML::Load(std::string(yaml));
        } catch (const YAML::Exception& e) {
            throw Error(source, "", "YAML parse error at " + describe_mark(e.mark) + ": " + e.msg);
        }
        // an empty file is an empty mapping; anything else at the top must be a mapping
        if (node.IsNull()) {
            node = YAML::Node(YAML::NodeType::Map);
        }
        if (!node.IsMap()) {
            throw Error(source, "", "expected a mapping of keys at the top level");
        }
        doc.root_ = node;
        doc.record(node, "", source);
        doc.first_source_ = std::move(source);
        return doc;
    }

    Document Document::from_file(const std::filesystem::path& file) {
        std::ifstream in(file);
        if (!in) {
            throw Error(file.string(), "", "cannot open the file");
        }
        std::stringstream text;
        text << in.rdbuf();
        Document doc = from_string(text.str(), file.string());
        doc.files_.push_back(file);
        return doc;
    }

    Document Document::layered(const std::vector<std::filesystem::path>& files) {
        if (files.empty()) {
            throw Error("", "", "no configuration files given");
        }
        Document doc = from_file(files.front());
        for (std::size_t i = 1; i < files.size(); ++i) {
            if (std::filesystem::exists(files[i])) {
                doc.merge(from_file(files[i]));
            }
        }
        return doc;
    }

    void Document::merge(const Document& over) {
        // each key of `over` takes the source recorded for it there
        for (const auto& kv : over.root_) {
            const std::string key = kv.first.as<std::string>();
            root_[key]            = merge_nodes(root_[key], kv.second, key, over.origin(key), *this);
        }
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
                const std::string key   = kv.first.as<std::string>();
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
                record(kv.second, join_path(path, kv.first.as<std::string>()), source);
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
        if (node_ && !node_.IsNull() && !node_.IsMap()) {
            fail_at(path_, "expected a mapping of keys, got " + describe(node_));
        }
    }

    YAML::Node Reader::take(std::string_view key) {
        taken_.emplace(key);
        if (!node_ || node_.IsNull()) {
            return YAML::Node(YAML::NodeType::Undefined);
        }
        const std::string k(key);
        // yaml-cpp's const operator[] does not insert; a null value counts as absent
        const YAML::Node& map = node_;
        YAML::Node n          = map[k];
        if (!n || n.IsNull()) {
            return YAML::Node(YAML::NodeType::Undefined);
        }
        return n;
    }

    Reader& Reader::section(std::string_view key, const std::function<void(Reader&)>& read_section) {
        if (YAML::Node n = take(key)) {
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
        return n && !n.IsNull();
    }

    std::vector<std::string> Reader::keys() const {
        std::vector<std::string> out;
        if (node_ && node_.IsMap()) {
            for (const auto& kv : node_) {
                out.push_back(kv.first.as<std::string>());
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
        // YAML's .inf/.nan spellings are not accepted: configuration values are finite
        std::size_t used = 0;
        double v         = 0.0;
        try {
            v = std::stod(text, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != text.size() || text.empty() || !std::isfinite(v)) {
            fail_at(path, "expected a finite number" + unit_suffix(unit) + ", got '" + text + "'");
        }
        value = v;
    }

    void Reader::decode(const YAML::Node& n,
                        const std::string& path,
                        std::string& value,
                        std::string_view /*unit*/) const {
        value = scalar(n, path, "a string");
    }

}  // namespace kestrel::config
