// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <chrono>
#include <cmath>
#include <concepts>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

/// Typed configuration from layered YAML files.
///
/// This is the only code in Kestrel that indexes YAML by string. A configuration is a plain struct with defaults;
/// a free function `void read(config::Reader&, T&)` (found by argument-dependent lookup) names its keys, and
/// `config::read<T>(document)` fills it. Every problem is a `config::Error` naming the file, the key path and what
/// was expected.
namespace kestrel::config {

    /// Any configuration problem. what() reads "<file>: <key.path>: <problem>".
    class Error : public std::runtime_error {
    public:
        Error(std::string file, std::string key_path, std::string problem);

        const std::string& file() const { return file_; }
        const std::string& key_path() const { return key_path_; }
        const std::string& problem() const { return problem_; }

    private:
        std::string file_;
        std::string key_path_;
        std::string problem_;
    };

    /// An inclusive range a value must lie in.
    template <typename T>
    struct Range {
        T min;
        T max;
    };
    template <typename T>
    Range(T, T) -> Range<T>;

    /// A YAML mapping merged from one or more layers, remembering which source set each key.
    class Document {
    public:
        /// Parses one file. A missing file, a parse error or a top level that is not a mapping is an Error.
        static Document from_file(const std::filesystem::path& file);
        /// Parses text; `source` names it in error messages.
        static Document from_string(std::string_view yaml, std::string source);
        /// Merges layers in order (default -> platform -> robot -> role). The first file must exist; later missing
        /// files are skipped. Mappings merge key by key; scalars and sequences replace.
        static Document layered(const std::vector<std::filesystem::path>& files);

        /// Lays `over` on top of this document (same rules as layered()).
        void merge(const Document& over);

        /// The files this document was read from, in layer order.
        const std::vector<std::filesystem::path>& files() const { return files_; }
        /// The merged tree (for the Reader).
        const YAML::Node& root() const { return root_; }
        /// The source that set `key_path` (or its closest set ancestor).
        std::string origin(std::string_view key_path) const;

    private:
        void record(const YAML::Node& node, const std::string& path, const std::string& source);
        static YAML::Node merge_nodes(const YAML::Node& base,
                                      const YAML::Node& over,
                                      const std::string& path,
                                      const std::string& source,
                                      Document& into);

        YAML::Node root_{YAML::NodeType::Map};
        std::map<std::string, std::string, std::less<>> origins_;
        std::vector<std::filesystem::path> files_;
        std::string first_source_;
    };

    class Reader;

    /// A struct readable from configuration: `void read(Reader&, T&)` exists for it.
    template <typename T>
    concept Readable = requires(Reader& r, T& t) {
        read(r, t);
    };

    /// Reads one mapping into a typed struct. Absent keys keep the struct's defaults. Keys present in the document
    /// but never read are an error when the reader finishes, listing the known keys.
    class Reader {
    public:
        /// A reader over `node` (a mapping or null) at `path` of `document`.
        Reader(const Document& document, const YAML::Node& node, std::string path);

        /// Reads `key` into `value` if present.
        template <typename T>
        Reader& field(std::string_view key, T& value, std::string_view unit = "") {
            if (YAML::Node n = take(key)) {
                decode(n, child_path(key), value, unit);
            }
            return *this;
        }

        /// Reads `key` into `value` if present and checks min <= value <= max.
        template <typename T, typename U>
        Reader& field(std::string_view key, T& value, Range<U> range, std::string_view unit = "") {
            if (YAML::Node n = take(key)) {
                const std::string path = child_path(key);
                decode(n, path, value, unit);
                check_range(path, value, range, unit);
            }
            return *this;
        }

        /// Reads an enumeration from its name.
        template <typename E>
        requires std::is_enum_v<E> Reader& field(std::string_view key,
                                                 E& value,
                                                 std::initializer_list<std::pair<std::string_view, E>> names) {
            if (YAML::Node n = take(key)) {
                const std::string path = child_path(key);
                const std::string text = scalar(n, path, "one of " + join_names(names));
                for (const auto& [name, e] : names) {
                    if (name == text) {
                        value = e;
                        return *this;
                    }
                }
                fail_at(path, "expected one of " + join_names(names) + ", got '" + text + "'");
            }
            return *this;
        }

        /// Reads a nested mapping into a struct with its own read() function.
        template <Readable T>
        Reader& object(std::string_view key, T& value) {
            if (YAML::Node n = take(key)) {
                Reader sub(*document_, n, child_path(key));
                read(sub, value);
                sub.finish();
            }
            return *this;
        }

        /// Reads a nested mapping with a callback.
        Reader& section(std::string_view key, const std::function<void(Reader&)>& read_section);

        /// Reads a sequence of scalars, vectors or Readable structs.
        template <typename T>
        Reader& list(std::string_view key, std::vector<T>& values) {
            if (YAML::Node n = take(key)) {
                decode(n, child_path(key), values, "");
            }
            return *this;
        }

        /// Whether `key` is present in this mapping.
        bool has(std::string_view key) const;
        /// The keys present in this mapping, in document order.
        std::vector<std::string> keys() const;
        /// Throws an Error naming the file and `key` below this reader's path.
        [[noreturn]] void fail(std::string_view key, std::string_view problem) const;
        /// Throws an Error naming the file and this reader's own path.
        [[noreturn]] void fail(std::string_view problem) const;
        /// Throws if the mapping holds keys that were never read.
        void finish() const;

        /// This reader's key path ("" at the top level).
        const std::string& path() const { return path_; }

    private:
        YAML::Node take(std::string_view key);
        std::string child_path(std::string_view key) const;
        [[noreturn]] void fail_at(const std::string& path, std::string_view problem) const;
        std::string scalar(const YAML::Node& n, const std::string& path, std::string_view expected) const;
        static std::string describe(const YAML::Node& n);

        template <typename E>
        static std::string join_names(std::initializer_list<std::pair<std::string_view, E>> names) {
            std::string out;
            for (const auto& [name, e] : names) {
                out += (out.empty() ? "" : ", ") + std::string(name);
            }
            return out;
        }

        template <typename T, typename U>
        void check_range(const std::string& path, const T& value, const Range<U>& range, std::string_view unit) const {
            if constexpr (std::is_arithmetic_v<T>) {
                if (!(value >= static_cast<T>(range.min) && value <= static_cast<T>(range.max))) {
                    std::ostringstream s;
                    s << "expected " << range.min << " .. " << range.max << (unit.empty() ? "" : " ") << unit
                      << ", got " << value;
                    fail_at(path, s.str());
                }
            } else if constexpr (requires {
                                     typename T::rep;
                                     typename T::period;
                                 }) {
                check_range(path,
                            std::chrono::duration<double>(value).count(),
                            Range<double>{std::chrono::duration<double>(range.min).count(),
                                          std::chrono::duration<double>(range.max).count()},
                            unit.empty() ? "s" : unit);
            } else if constexpr (requires {
                                     value.size();
                                     value[0];
                                 }) {
                for (std::size_t i = 0; i < static_cast<std::size_t>(value.size()); ++i) {
                    check_range(path + "[" + std::to_string(i) + "]", value[i], range, unit);
                }
            } else {
                static_assert(std::is_arithmetic_v<T>, "config::Range needs an arithmetic, duration or sequence field");
            }
        }

        // decoders for each supported field type
        void decode(const YAML::Node& n, const std::string& path, bool& value, std::string_view unit) const;
        void decode(const YAML::Node& n, const std::string& path, double& value, std::string_view unit) const;
        void decode(const YAML::Node& n, const std::string& path, std::string& value, std::string_view unit) const;

        void decode(const YAML::Node& n, const std::string& path, float& value, std::string_view unit) const {
            double d = 0.0;
            decode(n, path, d, unit);
            value = static_cast<float>(d);
        }

        template <std::integral T>
        requires(!std::same_as<T, bool>) void decode(const YAML::Node& n,
                                                     const std::string& path,
                                                     T& value,
                                                     std::string_view unit) const {
            const std::string text = scalar(n, path, "an integer");
            long long v            = 0;
            std::size_t used       = 0;
            try {
                v = std::stoll(text, &used, 0);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != text.size() || text.empty()) {
                fail_at(path, "expected an integer" + unit_suffix(unit) + ", got '" + text + "'");
            }
            if (v < static_cast<long long>(std::numeric_limits<T>::min()) ||
                (v > 0 && static_cast<unsigned long long>(v) > std::numeric_limits<T>::max())) {
                fail_at(path, "expected an integer that fits its type, got " + text);
            }
            value = static_cast<T>(v);
        }

        template <typename Rep, typename Period>
        void decode(const YAML::Node& n,
                    const std::string& path,
                    std::chrono::duration<Rep, Period>& value,
                    std::string_view unit) const {
            double seconds = 0.0;
            decode(n, path, seconds, unit.empty() ? "s" : unit);
            value =
                std::chrono::duration_cast<std::chrono::duration<Rep, Period>>(std::chrono::duration<double>(seconds));
        }

        template <typename S, int R, int C, int O, int MR, int MC>
        void decode(const YAML::Node& n,
                    const std::string& path,
                    Eigen::Matrix<S, R, C, O, MR, MC>& value,
                    std::string_view unit) const {
            static_assert(R > 0 && C > 0, "config reads fixed-size Eigen types only");
            // a vector is a flat sequence; a matrix is a sequence of rows or a flat row-major sequence
            const int size = R * C;
            if (!n.IsSequence()) {
                fail_at(path, "expected a sequence of " + std::to_string(size) + " numbers, got " + describe(n));
            }
            std::vector<YAML::Node> flat;
            for (const auto& row : n) {
                if (row.IsSequence()) {
                    for (const auto& e : row) {
                        flat.push_back(e);
                    }
                } else {
                    flat.push_back(row);
                }
            }
            if (static_cast<int>(flat.size()) != size) {
                fail_at(path,
                        "expected " + std::to_string(size) + " numbers" +
                            (C > 1 && R > 1 ? " (" + std::to_string(R) + "x" + std::to_string(C) + ")" : "") +
                            ", got " + std::to_string(flat.size()));
            }
            for (int i = 0; i < size; ++i) {
                double d = 0.0;
                decode(flat[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]", d, unit);
                value(i / C, i % C) = static_cast<S>(d);
            }
        }

        template <typename T>
        void decode(const YAML::Node& n, const std::string& path, std::vector<T>& values, std::string_view unit) const {
            if (!n.IsSequence()) {
                fail_at(path, "expected a sequence, got " + describe(n));
            }
            values.clear();
            std::size_t i = 0;
            for (const auto& e : n) {
                T v{};
                decode_element(e, path + "[" + std::to_string(i++) + "]", v, unit);
                values.push_back(std::move(v));
            }
        }

        template <typename T, std::size_t N>
        void decode(const YAML::Node& n,
                    const std::string& path,
                    std::array<T, N>& values,
                    std::string_view unit) const {
            if (!n.IsSequence() || n.size() != N) {
                fail_at(path, "expected a sequence of " + std::to_string(N) + " values, got " + describe(n));
            }
            for (std::size_t i = 0; i < N; ++i) {
                decode_element(n[i], path + "[" + std::to_string(i) + "]", values[i], unit);
            }
        }

        template <Readable T>
        void decode(const YAML::Node& n, const std::string& path, T& value, std::string_view /*unit*/) const {
            Reader sub(*document_, n, path);
            read(sub, value);
            sub.finish();
        }

        template <typename T>
        void decode_element(const YAML::Node& n, const std::string& path, T& value, std::string_view unit) const {
            decode(n, path, value, unit);
        }

        static std::string unit_suffix(std::string_view unit) {
            return unit.empty() ? "" : " (" + std::string(unit) + ")";
        }

        const Document* document_;
        YAML::Node node_;
        std::string path_;
        std::set<std::string, std::less<>> taken_;
    };

    /// Default-constructs a T and fills it from the document's top level; unknown keys are an Error.
    template <Readable T>
    T read(const Document& document) {
        T value{};
        Reader reader(document, document.root(), "");
        read(reader, value);
        reader.finish();
        return value;
    }

    /// Reads a T from one file.
    template <Readable T>
    T read_file(const std::filesystem::path& file) {
        return read<T>(Document::from_file(file));
    }

}  // namespace kestrel::config
