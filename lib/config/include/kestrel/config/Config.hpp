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
#include <new>
#include <optional>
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
/// This is the only code in Kestrel that indexes YAML by string. A configuration is a plain struct; a free function
/// `void read(config::Reader&, T&)` (found by argument-dependent lookup) names its keys, and
/// `config::read<T>(document)` fills it. Every problem is a `config::Error` whose what() reads
/// "<file>: <key.path>: <problem>"; no yaml-cpp exception and no std::bad_alloc leaves this library.
///
/// The rules every Kestrel file follows (the config library enforces them; the other loaders, lens, world, model and
/// URDF files, use the same messages):
///
/// - **Complete default layer.** The first file of a layered document (the default) gives every key the struct's
///   read() reads; overlays (platform, robot, role) give some and replace those. A key the merged document lacks is
///   an error ("missing; expected a number (m)"): the struct's built-in values are never used silently. A key that is
///   genuinely optional is declared so in read(), with Reader::optional(), and its built-in value is documented there.
///   Document::partial_from_string() reads text whose missing keys keep the built-in values; it exists for unit
///   tests of single keys and is never used for files on disk.
/// - **Every key has a value.** `key:` with nothing after it (or `~`, `null`) is an error ("no value; expected ...").
/// - **Each key once.** A key given twice in one mapping, at any depth, is an error naming both lines.
/// - **Keys are plain scalars.** `? [a, b] : 1` or `{a: 1}: 2` is an error naming the line.
/// - **Decimal numbers only.** Integers match `-?(0|[1-9][0-9]*)`: a leading zero (0640), a '+' sign, hex (0x10) or
///   a fraction is an error, so 0640 is never octal. Real numbers are decimal (`-1.5`, `2e-3`, `.5`); a leading zero
///   before more digits (`007.5`), hex floats, `.inf` and `.nan` are errors. Values are finite.
/// - **Bounded input.** A file is a regular file of at most MAX_FILE_BYTES (a directory is "is a directory, expected
///   a YAML file"); mappings and sequences nest at most MAX_DEPTH deep; aliases may not expand the document beyond
///   MAX_NODES nodes; a sequence holds at most MAX_LIST_LENGTH elements unless its read() gives a smaller bound.
///   Loaders bound their own sizes (field dimensions, image sizes, model sizes) with Range and list bounds.
/// - **Unknown keys are errors**, listing the known keys (a misspelt key never passes silently).
/// - **Hot reload.** A reload that fails (a missing default, a parse error, a failed check) keeps the running values
///   and logs an error naming the file (framework's Configuration word).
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

    /// The largest configuration file read, in bytes (a kid-size robot's biggest file is a few tens of KiB).
    inline constexpr std::size_t MAX_FILE_BYTES = std::size_t{4} << 20;
    /// The deepest nesting of mappings and sequences accepted.
    inline constexpr int MAX_DEPTH = 32;
    /// The most nodes a document may expand to through aliases (a plain file has fewer nodes than bytes).
    inline constexpr std::size_t MAX_NODES = std::size_t{1} << 20;
    /// The longest sequence Reader::list() accepts unless the read() function gives a smaller bound.
    inline constexpr std::size_t MAX_LIST_LENGTH = 10000;

    /// An inclusive range a value must lie in.
    template <typename T>
    struct Range {
        T min;
        T max;
    };
    template <typename T>
    Range(T, T) -> Range<T>;

    /// The text of a file of at most `max_bytes`: a missing file, a directory, something that is not a regular file
    /// or a larger file is an Error naming it. Other loaders (URDF, model files) read their files through this.
    std::string read_text(const std::filesystem::path& file, std::size_t max_bytes = MAX_FILE_BYTES);

    /// Whether `text` is a decimal integer as configuration files write it: `-?(0|[1-9][0-9]*)`.
    bool is_decimal_integer(std::string_view text);
    /// Whether `text` is a decimal real number as configuration files write it (see the rules above).
    bool is_decimal_number(std::string_view text);

    /// A YAML mapping merged from one or more layers, remembering which source set each key.
    class Document {
    public:
        /// Parses one file (read_text's rules). A parse error, a duplicate or non-scalar key, nesting beyond
        /// MAX_DEPTH or a top level that is not a mapping is an Error.
        static Document from_file(const std::filesystem::path& file);
        /// Parses text; `source` names it in error messages. The text is a complete default layer.
        static Document from_string(std::string_view yaml, std::string source);
        /// Parses text whose missing keys keep the struct's built-in values: for unit tests of single keys only,
        /// never for files on disk. Every other rule holds.
        static Document partial_from_string(std::string_view yaml, std::string source);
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
        /// Whether a key the document lacks is an error (every document but partial_from_string's).
        bool complete() const { return complete_; }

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
        bool complete_ = true;
    };

    class Reader;

    /// A struct readable from configuration: `void read(Reader&, T&)` exists for it.
    template <typename T>
    concept Readable = requires(Reader& r, T& t) {
        read(r, t);
    };

    /// Reads one mapping into a typed struct. field(), object(), section() and list() read keys the document must
    /// give (a missing key is an Error, see the rules above); optional() reads a key that may be left out. Keys
    /// present in the document but never read are an error when the reader finishes, listing the known keys.
    class Reader {
    public:
        /// A reader over `node` (a mapping) at `path` of `document`.
        Reader(const Document& document, const YAML::Node& node, std::string path);

        /// Reads `key` into `value`.
        template <typename T>
        Reader& field(std::string_view key, T& value, std::string_view unit = "") {
            if (YAML::Node n = take(key, expected<T>(unit), true)) {
                decode(n, child_path(key), value, unit);
            }
            return *this;
        }

        /// Reads `key` into `value` and checks min <= value <= max.
        template <typename T, typename U>
        Reader& field(std::string_view key, T& value, Range<U> range, std::string_view unit = "") {
            if (YAML::Node n = take(key, expected<T>(unit), true)) {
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
            if (YAML::Node n = take(key, "one of " + join_names(names), true)) {
                decode_enum(n, child_path(key), value, names);
            }
            return *this;
        }

        /// Reads `key` into `value` when the document gives it; otherwise `value` keeps what it holds, which the
        /// read() function documents. For keys that are genuinely optional only: most keys use field().
        template <typename T>
        Reader& optional(std::string_view key, T& value, std::string_view unit = "") {
            if (YAML::Node n = take(key, expected<T>(unit), false)) {
                decode(n, child_path(key), value, unit);
            }
            return *this;
        }

        /// optional() with a range check.
        template <typename T, typename U>
        Reader& optional(std::string_view key, T& value, Range<U> range, std::string_view unit = "") {
            if (YAML::Node n = take(key, expected<T>(unit), false)) {
                const std::string path = child_path(key);
                decode(n, path, value, unit);
                check_range(path, value, range, unit);
            }
            return *this;
        }

        /// Reads an optional nested mapping: `value` holds a T when the document gives `key`, else nothing.
        template <Readable T>
        Reader& optional(std::string_view key, std::optional<T>& value) {
            if (YAML::Node n = take(key, "a mapping", false)) {
                decode(n, child_path(key), value.emplace(), "");
            } else {
                value.reset();
            }
            return *this;
        }

        /// Reads a nested mapping into a struct with its own read() function.
        template <Readable T>
        Reader& object(std::string_view key, T& value) {
            if (YAML::Node n = take(key, "a mapping", true)) {
                decode(n, child_path(key), value, "");
            }
            return *this;
        }

        /// Reads a nested mapping with a callback.
        Reader& section(std::string_view key, const std::function<void(Reader&)>& read_section);

        /// Reads a sequence of scalars, vectors or Readable structs of at most `max_length` elements.
        template <typename T>
        Reader& list(std::string_view key, std::vector<T>& values, std::size_t max_length = MAX_LIST_LENGTH) {
            if (YAML::Node n = take(key, "a sequence", true)) {
                decode_list(n, child_path(key), values, "", max_length);
            }
            return *this;
        }

        /// Whether `key` is present in this mapping (with a value or not).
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
        /// The document being read.
        const Document& document() const { return *document_; }

    private:
        // the value of `key`; absent: an Error when `required` in a complete document, else an undefined node
        YAML::Node take(std::string_view key, const std::string& expected, bool required);
        std::string child_path(std::string_view key) const;
        // " ('heigth' is given: a misspelling?)" when a key of this mapping is a letter or two from `key`
        std::string misspelt(std::string_view key) const;
        [[noreturn]] void fail_at(const std::string& path, std::string_view problem) const;
        std::string scalar(const YAML::Node& n, const std::string& path, std::string_view expected) const;
        static std::string describe(const YAML::Node& n);

        // what a field of type T holds, for "missing; expected ..." messages
        template <typename T>
        static std::string expected(std::string_view unit) {
            if constexpr (std::is_same_v<T, bool>) {
                return "true or false";
            } else if constexpr (std::is_integral_v<T>) {
                return "an integer" + unit_suffix(unit);
            } else if constexpr (std::is_floating_point_v<T>) {
                return "a number" + unit_suffix(unit);
            } else if constexpr (std::is_same_v<T, std::string>) {
                return "a string";
            } else if constexpr (requires {
                                     typename T::rep;
                                     typename T::period;
                                 }) {
                return "a number" + unit_suffix(unit.empty() ? "s" : unit);
            } else if constexpr (requires { T::RowsAtCompileTime; }) {
                return "a sequence of " + std::to_string(T::RowsAtCompileTime * T::ColsAtCompileTime) + " numbers" +
                       unit_suffix(unit);
            } else if constexpr (requires { std::tuple_size<T>::value; }) {
                return "a sequence of " + std::to_string(std::tuple_size<T>::value) + " values" + unit_suffix(unit);
            } else if constexpr (Readable<T>) {
                return "a mapping";
            } else {
                return "a sequence";
            }
        }

        template <typename E>
        static std::string join_names(std::initializer_list<std::pair<std::string_view, E>> names) {
            std::string out;
            for (const auto& [name, e] : names) {
                out += (out.empty() ? "" : ", ") + std::string(name);
            }
            return out;
        }

        template <typename E>
        void decode_enum(const YAML::Node& n,
                         const std::string& path,
                         E& value,
                         std::initializer_list<std::pair<std::string_view, E>> names) const {
            const std::string text = scalar(n, path, "one of " + join_names(names));
            for (const auto& [name, e] : names) {
                if (name == text) {
                    value = e;
                    return;
                }
            }
            fail_at(path, "expected one of " + join_names(names) + ", got '" + text + "'");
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
        // a decimal integer in min .. max (the type's limits)
        long long decode_integer(const YAML::Node& n,
                                 const std::string& path,
                                 long long min,
                                 unsigned long long max,
                                 std::string_view unit) const;
        unsigned long long decode_unsigned(const YAML::Node& n,
                                           const std::string& path,
                                           unsigned long long max,
                                           std::string_view unit) const;

        void decode(const YAML::Node& n, const std::string& path, float& value, std::string_view unit) const {
            double d = 0.0;
            decode(n, path, d, unit);
            if (std::abs(d) > static_cast<double>(std::numeric_limits<float>::max())) {
                fail_at(path, "expected a number that fits a float" + unit_suffix(unit) + ", got '" + n.Scalar() + "'");
            }
            value = static_cast<float>(d);
        }

        template <std::integral T>
        requires(!std::same_as<T, bool>) void decode(const YAML::Node& n,
                                                     const std::string& path,
                                                     T& value,
                                                     std::string_view unit) const {
            if constexpr (std::is_unsigned_v<T>) {
                value = static_cast<T>(decode_unsigned(n, path, std::numeric_limits<T>::max(), unit));
            } else {
                value = static_cast<T>(decode_integer(n,
                                                      path,
                                                      static_cast<long long>(std::numeric_limits<T>::min()),
                                                      static_cast<unsigned long long>(std::numeric_limits<T>::max()),
                                                      unit));
            }
        }

        template <typename Rep, typename Period>
        void decode(const YAML::Node& n,
                    const std::string& path,
                    std::chrono::duration<Rep, Period>& value,
                    std::string_view unit) const {
            double seconds = 0.0;
            decode(n, path, seconds, unit.empty() ? "s" : unit);
            // a duration's count must fit its representation (a year in nanoseconds still does)
            const double count = seconds * static_cast<double>(Period::den) / static_cast<double>(Period::num);
            if (!(std::abs(count) < 9e18)) {
                fail_at(path, "expected a duration that fits its type, got '" + n.Scalar() + "' s");
            }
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
            if (!n.IsSequence() || n.size() > static_cast<std::size_t>(size)) {
                fail_at(path, "expected a sequence of " + std::to_string(size) + " numbers, got " + describe(n));
            }
            std::vector<YAML::Node> flat;
            for (const auto& row : n) {
                if (row.IsSequence()) {
                    for (const auto& e : row) {
                        flat.push_back(e);
                        if (flat.size() > static_cast<std::size_t>(size)) {
                            break;
                        }
                    }
                } else {
                    flat.push_back(row);
                }
            }
            if (static_cast<int>(flat.size()) != size) {
                fail_at(path,
                        "expected " + std::to_string(size) + " numbers" +
                            (C > 1 && R > 1 ? " (" + std::to_string(R) + "x" + std::to_string(C) + ")" : "") +
                            ", got " +
                            (flat.size() > static_cast<std::size_t>(size) ? "more" : std::to_string(flat.size())));
            }
            for (int i = 0; i < size; ++i) {
                double d = 0.0;
                decode(flat[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]", d, unit);
                value(i / C, i % C) = static_cast<S>(d);
            }
        }

        template <typename T>
        void decode_list(const YAML::Node& n,
                         const std::string& path,
                         std::vector<T>& values,
                         std::string_view unit,
                         std::size_t max_length) const {
            if (!n.IsSequence()) {
                fail_at(path, "expected a sequence, got " + describe(n));
            }
            if (n.size() > max_length) {
                fail_at(
                    path,
                    "expected at most " + std::to_string(max_length) + " elements, got " + std::to_string(n.size()));
            }
            values.clear();
            values.reserve(n.size());
            std::size_t i = 0;
            for (const auto& e : n) {
                T v{};
                decode_element(e, path + "[" + std::to_string(i++) + "]", v, unit);
                values.push_back(std::move(v));
            }
        }

        template <typename T>
        void decode(const YAML::Node& n, const std::string& path, std::vector<T>& values, std::string_view unit) const {
            decode_list(n, path, values, unit, MAX_LIST_LENGTH);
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
            if (!n || n.IsNull()) {
                fail_at(path, "no value; expected " + expected<T>(unit));
            }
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

    /// Runs `body` and turns any yaml-cpp exception or std::bad_alloc into an Error naming `source`: the last line of
    /// defence that keeps lower-layer exceptions inside the loaders.
    template <typename F>
    auto guarded(const std::string& source, F&& body) -> decltype(body()) {
        try {
            return body();
        } catch (const Error&) {
            throw;
        } catch (const YAML::Exception& e) {
            throw Error(source, "", "YAML: " + e.msg);
        } catch (const std::bad_alloc&) {
            throw Error(source, "", "too large to load (out of memory)");
        }
    }

    /// Default-constructs a T and fills it from the document's top level; unknown keys are an Error.
    template <Readable T>
    T read(const Document& document) {
        return guarded(document.origin(""), [&document] {
            T value{};
            Reader reader(document, document.root(), "");
            read(reader, value);
            reader.finish();
            return value;
        });
    }

    /// Reads a T from one file.
    template <Readable T>
    T read_file(const std::filesystem::path& file) {
        return read<T>(Document::from_file(file));
    }

}  // namespace kestrel::config
