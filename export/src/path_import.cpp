#include "campath/export/path_import.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "campath/document_validation.h"
#include "campath/export/csv_import.h"
#include "campath/export/gltf_import.h"
#include "campath/export/nerfstudio_import.h"

namespace campath {
namespace {

using Code = Diagnostic::Code;
constexpr int kMaxJsonDepth = 64;

std::string lowerExtension(const std::string& file) {
    std::string ext = std::filesystem::path(file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// The fit of `samples` (placed at `field`) into result.
void fitInto(const std::vector<PoseSample>& samples, const std::string& field, const ImportOptions& options,
             ImportResult& result) {
    Diagnostics checks = checkPoseSamples(samples, field);
    result.diagnostics.insert(result.diagnostics.end(), checks.begin(), checks.end());
    if (hasErrors(result.diagnostics)) return;
    FitReport report;
    Document doc = fitKeyframes(samples, options.tolerance, report);
    result.fit = report;
    if (!report.met)
        result.diagnostics.push_back(Diagnostic::atField(
            Diagnostic::Severity::Warning, Code::OutOfRange, field,
            "the fit misses the tolerance with every pose a key (position " + std::to_string(report.maxPositionError) +
                ", direction " + std::to_string(report.maxDirectionDegrees) + " deg, fov " +
                std::to_string(report.maxFovDegrees) + " deg, time " + std::to_string(report.maxTimeError) + " s)"));
    Diagnostics released = releaseInfeasiblePins(doc, field);
    result.diagnostics.insert(result.diagnostics.end(), released.begin(), released.end());
    result.document = std::move(doc);
}

// Parses JSON text with the nesting bounded; nullopt and an error with line and column otherwise.
std::optional<nlohmann::json> parseJson(std::string_view text, Diagnostics& d) {
    const nlohmann::json::parser_callback_t depth = [](int level, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (level > kMaxJsonDepth) throw std::runtime_error("JSON nested deeper than 64 levels");
        return true;
    };
    try {
        return nlohmann::json::parse(text.begin(), text.end(), depth);
    } catch (const nlohmann::json::parse_error& e) {
        Diagnostic diag = Diagnostic::atField(Diagnostic::Severity::Error, Code::MalformedJson, "", "malformed JSON");
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        diag.line = line;
        diag.column = column;
        d.push_back(diag);
    } catch (const std::exception& e) {
        d.push_back(Diagnostic::atField(Diagnostic::Severity::Error, Code::MalformedJson, "", e.what()));
    }
    return std::nullopt;
}

}  // namespace

std::optional<ImportFormat> parseImportFormat(std::string_view name) {
    if (name == "nerfstudio") return ImportFormat::Nerfstudio;
    if (name == "gltf") return ImportFormat::Gltf;
    if (name == "csv") return ImportFormat::Csv;
    return std::nullopt;
}

std::optional<ImportFormat> guessImportFormat(const std::string& file, std::string_view bytes) {
    if (bytes.size() >= 4 && bytes.substr(0, 4) == "glTF") return ImportFormat::Gltf;
    const std::string ext = lowerExtension(file);
    if (ext == ".glb" || ext == ".gltf") return ImportFormat::Gltf;
    if (ext == ".csv") return ImportFormat::Csv;
    if (ext == ".json") return ImportFormat::Nerfstudio;
    const std::string_view head = bytes.substr(0, 4096);
    if (head.find("\"asset\"") != std::string_view::npos) return ImportFormat::Gltf;
    if (head.find("\"camera_path\"") != std::string_view::npos || head.find("\"keyframes\"") != std::string_view::npos)
        return ImportFormat::Nerfstudio;
    if (head.find("time") != std::string_view::npos && head.find("px") != std::string_view::npos) return ImportFormat::Csv;
    return std::nullopt;
}

std::optional<std::string> readBoundedFile(const std::string& file, std::size_t maxBytes, Diagnostics& d) {
    const auto refuse = [&](Code code, const std::string& message) {
        d.push_back(Diagnostic::atFile(code, file, message));
        return std::optional<std::string>();
    };
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) return refuse(Code::FileUnreadable, std::string("cannot open: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) return refuse(Code::NotARegularFile, "not a regular file; refused");
    if (static_cast<std::size_t>(st.st_size) > maxBytes)
        return refuse(Code::FileTooLarge, "file is larger than " + std::to_string(maxBytes >> 20) + " MiB; refused");
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) return refuse(Code::FileUnreadable, std::string("cannot open: ") + std::strerror(errno));
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
        ::close(fd);
        return refuse(Code::NotARegularFile, "not a regular file; refused");
    }
    std::string text(std::min(static_cast<std::size_t>(opened.st_size), maxBytes) + 1, '\0');
    std::size_t got = 0;
    for (;;) {
        if (got == text.size()) {
            if (text.size() > maxBytes) break;
            text.resize(std::min(text.size() * 2, maxBytes + 1));
        }
        const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            return refuse(Code::FileUnreadable, std::string("cannot read: ") + std::strerror(e));
        }
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    ::close(fd);
    if (got > maxBytes) return refuse(Code::FileTooLarge, "file is larger than " + std::to_string(maxBytes >> 20) + " MiB (grew while read); refused");
    text.resize(got);
    return text;
}

ImportResult importPathBytes(std::string_view bytes, const std::string& name, const std::string& baseDir,
                             const ImportOptions& options) {
    ImportResult result;
    const auto finish = [&]() {
        for (Diagnostic& d : result.diagnostics)
            if (d.file.empty()) d.file = name;
        if (hasErrors(result.diagnostics)) result.document.reset();
        return result;
    };
    if (bytes.size() > kMaxImportFileBytes) {
        result.diagnostics.push_back(Diagnostic::atFile(Code::FileTooLarge, name, "file is larger than 64 MiB; refused"));
        return finish();
    }
    const std::optional<ImportFormat> format = options.format ? options.format : guessImportFormat(name, bytes);
    if (!format) {
        result.diagnostics.push_back(Diagnostic::atFile(Code::UnknownValue, name,
                                                        "unknown format (give --format nerfstudio|gltf|csv)"));
        return finish();
    }
    std::vector<PoseSample> samples;
    switch (*format) {
        case ImportFormat::Gltf: {
            Diagnostics d = readGltfCameraAnimation(bytes, baseDir, options.camera, samples);
            result.diagnostics.insert(result.diagnostics.end(), d.begin(), d.end());
            if (!hasErrors(d)) fitInto(samples, "animation", options, result);
            break;
        }
        case ImportFormat::Csv: {
            Diagnostics d = readCsvPoses(bytes, samples);
            result.diagnostics.insert(result.diagnostics.end(), d.begin(), d.end());
            if (!hasErrors(d)) fitInto(samples, "rows", options, result);
            break;
        }
        case ImportFormat::Nerfstudio: {
            const std::optional<nlohmann::json> root = parseJson(bytes, result.diagnostics);
            if (!root) break;
            if (!root->is_object()) {
                result.diagnostics.push_back(Diagnostic::atField(Diagnostic::Severity::Error, Code::WrongType, "",
                                                                 "not a nerfstudio camera path: the JSON is not an object"));
                break;
            }
            const auto keys = root->find("keyframes");
            if (keys != root->end() && !keys->is_array()) {
                result.diagnostics.push_back(Diagnostic::atField(Diagnostic::Severity::Error, Code::WrongType, "keyframes",
                                                                 std::string("must be an array, not ") + keys->type_name()));
            } else if (keys != root->end() && !keys->empty()) {
                Document doc;
                Diagnostics d = readNerfstudioKeyframes(*root, doc);
                result.diagnostics.insert(result.diagnostics.end(), d.begin(), d.end());
                if (!hasErrors(d)) result.document = std::move(doc);
            } else {
                Diagnostics d = readNerfstudioFrames(*root, samples);
                result.diagnostics.insert(result.diagnostics.end(), d.begin(), d.end());
                if (!hasErrors(d)) fitInto(samples, "camera_path", options, result);
            }
            break;
        }
    }
    // The result must be a document the editor accepts (the same rules as loading a scene).
    if (result.document) {
        Diagnostics rules = validateDocument(*result.document);
        result.diagnostics.insert(result.diagnostics.end(), rules.begin(), rules.end());
    }
    return finish();
}

ImportResult importPathFile(const std::string& file, const ImportOptions& options) {
    ImportResult result;
    const std::optional<std::string> bytes = readBoundedFile(file, kMaxImportFileBytes, result.diagnostics);
    if (!bytes) return result;
    const std::string baseDir = std::filesystem::path(file).parent_path().string();
    return importPathBytes(*bytes, file, baseDir.empty() ? "." : baseDir, options);
}

}  // namespace campath
