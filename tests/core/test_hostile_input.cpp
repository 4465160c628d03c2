// Issue 13, the core's part: hostile input (a tiny file that demands gigabytes, UTF-16, duplicate
// keys) and hostile file systems (FIFOs, devices, sockets, a full disk, planted symlinks, a save
// through a symlink, leftovers of a killed writer). Each case writes its hostile file itself and
// skips with a printed reason where this machine cannot make one.
#include <doctest/doctest.h>

#include <string>

#include "campath/atomic_file.h"
#include "campath/bake_budget.h"
#include "campath/camera_path.h"
#include "campath/document_validation.h"
#include "campath/scene_file.h"
#include "campath/stale_temporaries.h"
#include "hostile_files.h"
#include "test_support.h"

using campath::Diagnostic;
using Code = Diagnostic::Code;

namespace {

// n keyframes along x with table arc length of `samples` samples per segment, as scene JSON.
std::string tableScene(std::size_t n, int samples) {
    std::string text = "{\"version\": 1, \"settings\": {\"arcLength\": \"table\", \"arcLengthSamples\": " +
                       std::to_string(samples) + "}, \"keyframes\": [";
    for (std::size_t i = 0; i < n; ++i) {
        text += (i ? "," : "") + std::string("{\"position\":[") + std::to_string(i) +
                ",0,0],\"lookAt\":[" + std::to_string(i + 1) + ",0,0],\"velocity\":1,\"tangentLength\":1}";
    }
    return text + "]}";
}

const Diagnostic* find(const campath::Diagnostics& ds, Code code) {
    for (const Diagnostic& d : ds)
        if (d.code == code) return &d;
    return nullptr;
}

campath::Document smallDocument(double x = 0.0) {
    return testing::documentOf({testing::key({x, 0, 0}, {x, 0, -1}, 1, 1), testing::key({x + 4, 0, 0}, {x + 4, 0, -1}, 1, 1)});
}

}  // namespace

// --- item 1: cost budget

TEST_CASE("hostile: a 580 KB file asking 100000 table samples x 8000 segments is refused as over budget") {
    const std::string text = tableScene(8001, 100000);
    CHECK(text.size() < 700000);
    const campath::LoadResult r = campath::parseScene(text, "big.json");
    REQUIRE_FALSE(r.document);
    const Diagnostic* d = find(r.diagnostics, Code::OverBudget);
    REQUIRE(d);
    CHECK(d->severity == Diagnostic::Severity::Error);
    CHECK(d->field == "settings.arcLengthSamples");
    CHECK(d->message.find("100000 samples x 8000 segments needs ~12.8 GB, over the 1 GiB budget") != std::string::npos);
    CHECK(d->text().find("settings.arcLengthSamples: 100000 samples x 8000 segments") != std::string::npos);
}

TEST_CASE("hostile: validateDocument and the bake both hold the budget; within it nothing changes") {
    campath::PathSettings table;
    table.arcLength = campath::ArcLengthMethod::TableLerp;
    table.arcLengthSamples = 100000;
    std::vector<campath::Keyframe> keys;
    for (int i = 0; i < 2001; ++i) keys.push_back(testing::key({i, 0, 0}, {i + 1, 0, 0}, 1, 1));
    const campath::Document over = testing::documentOf(keys, table);  // 2,000 x 100,001 x 16 B = 3.2 GB
    const campath::Diagnostics v = campath::validateDocument(over);
    REQUIRE(find(v, Code::OverBudget));
    // The bake refuses to allocate it too (the editor bakes what it edits): fewer samples, an error.
    const campath::CameraPath path(over);
    CHECK(path.settings().arcLengthSamples == campath::affordableArcLengthSamples(table, 2000));
    CHECK(campath::estimatedTableBytes(path.settings(), 2000) <= campath::kMaxBakeBytes);
    const campath::Diagnostics baked = path.diagnostics();
    REQUIRE(find(baked, Code::OverBudget));
    CHECK(find(baked, Code::OverBudget)->field == "settings.arcLengthSamples");
    // Exactly at the limit: accepted as written.
    campath::PathSettings fits = table;
    fits.arcLengthSamples = campath::affordableArcLengthSamples(table, 2000);
    CHECK(campath::validateDocument(testing::documentOf(keys, fits)).empty());
    fits.arcLengthSamples += 1;
    CHECK(find(campath::validateDocument(testing::documentOf(keys, fits)), Code::OverBudget));
    // The adaptive methods do not count against it.
    campath::PathSettings accurate = table;
    accurate.arcLength = campath::ArcLengthMethod::Accurate;
    CHECK(campath::validateDocument(testing::documentOf(keys, accurate)).empty());
}

// --- item 3: non-regular files are refused before they are opened

TEST_CASE("hostile: loadSceneFile refuses a FIFO, /dev/zero, a socket and a device without blocking or reading") {
    hostile::TempDir dir;
    std::string why;
    const auto refusedFast = [](const std::string& path) {
        // In a child: the old loader blocks forever in open() of a FIFO and reads /dev/zero until
        // memory runs out; 10 s is generous for a stat().
        const std::optional<int> code = hostile::runWithTimeout([&] {
            const campath::LoadResult r = campath::loadSceneFile(path);
            const Diagnostic* e = campath::firstError(r.diagnostics);
            return !r.document && e && e->code == Code::NotARegularFile && e->file == path ? 0 : 1;
        }, 10.0);
        CHECK_MESSAGE(code.has_value(), path << ": still loading after 10 s");
        if (code) CHECK_MESSAGE(*code == 0, path << ": not refused as NotARegularFile");
    };
    if (hostile::makeFifo(dir / "scene.fifo", why)) {
        refusedFast(dir / "scene.fifo");
        const campath::LoadResult r = campath::loadSceneFile(dir / "scene.fifo");
        REQUIRE(campath::firstError(r.diagnostics));
        CHECK(campath::firstError(r.diagnostics)->message.find("FIFO") != std::string::npos);
    } else {
        hostile::skip("FIFO", why);
    }
    refusedFast("/dev/zero");
    if (hostile::makeSocket(dir / "scene.sock", why)) refusedFast(dir / "scene.sock");
    else hostile::skip("socket", why);
    if (hostile::makeCharDevice(dir / "scene.dev", why)) refusedFast(dir / "scene.dev");
    else hostile::skip("character device", why);
    // A symlink to a FIFO is refused the same way (stat follows it).
    if (hostile::fs::exists(dir / "scene.fifo")) {
        hostile::fs::create_symlink(dir / "scene.fifo", dir / "link.json");
        refusedFast(dir / "link.json");
    }
    // A symlink to a regular scene file still loads.
    campath::saveSceneFile(dir / "real.json", smallDocument());
    hostile::fs::create_symlink(dir / "real.json", dir / "to-real.json");
    CHECK(campath::loadSceneFile(dir / "to-real.json").document);
}

TEST_CASE("hostile: loadSceneFile refuses a file over 512 MiB by its size (a sparse file, nothing read)") {
    hostile::TempDir dir;
    const std::string path = dir / "huge.json";
    { std::ofstream(path) << "{}"; }
    hostile::fs::resize_file(path, campath::kMaxSceneFileBytes + 1);
    const campath::LoadResult r = campath::loadSceneFile(path);
    REQUIRE(campath::firstError(r.diagnostics));
    CHECK(campath::firstError(r.diagnostics)->code == Code::FileTooLarge);
}

// --- "Also": UTF-16, duplicate keys

TEST_CASE("hostile: UTF-16 text (with either byte order mark or none) says so instead of \"invalid literal\"") {
    const std::string utf8 = "{\"version\": 1, \"keyframes\": []}";
    std::string le = "\xFF\xFE", be = "\xFE\xFF", bare;
    for (char c : utf8) {
        le += c, le += '\0';
        be += '\0', be += c;
        bare += c, bare += '\0';
    }
    for (const std::string& text : {le, be, bare}) {
        const campath::LoadResult r = campath::parseScene(text, "wide.json");
        CHECK_FALSE(r.document);
        REQUIRE(r.diagnostics.size() == 1);
        CHECK(r.diagnostics[0].code == Code::UnsupportedEncoding);
        CHECK(r.diagnostics[0].text() == "wide.json: UTF-16 is not supported, save as UTF-8");
    }
    CHECK(campath::parseScene(utf8, "narrow.json").document);
}

TEST_CASE("hostile: a key given twice warns at its place and the last value counts") {
    const std::string text = R"({"version": 1, "version": 1,
        "settings": {"easeFraction": 0.1, "easeFraction": 0.2},
        "keyframes": [
          {"position": [0, 0, 0], "lookAt": [0, 0, -1], "velocity": 1, "tangentLength": 1},
          {"position": [4, 0, 0], "lookAt": [4, 0, -1], "velocity": 1, "velocity": 3, "tangentLength": 1}]})";
    const campath::LoadResult r = campath::parseScene(text, "dup.json");
    REQUIRE(r.document);
    CHECK(r.document->keyframes[1].velocity == 3.0);
    CHECK(r.document->settings.easeFraction == 0.2);
    std::vector<std::string> places;
    for (const Diagnostic& d : r.diagnostics) {
        CHECK(d.severity == Diagnostic::Severity::Warning);
        CHECK(d.code == Code::DuplicateKey);
        places.push_back(d.place());
    }
    CHECK(places == std::vector<std::string>{"version", "settings.easeFraction", "keyframes[1].velocity"});
    const Diagnostic& key = r.diagnostics[2];
    CHECK(key.keyframe == std::optional<std::size_t>(1));
    CHECK(key.field == "velocity");
    // The same key in two different objects is no duplicate.
    CHECK(campath::parseScene(R"({"version": 1, "keyframes": [], "settings": {}})", "ok.json").diagnostics.empty());
}

// --- items 5 and 6: temporaries, symlinks, devices, modes, a full disk

TEST_CASE("hostile: a symlink planted at the old predictable temporary names is left alone, its target unchanged") {
    hostile::TempDir dir;
    const std::string victim = dir / "victim.txt";
    hostile::writeText(victim, "precious\n");
    const std::string scene = dir / "scene.json";
    // The names the writers used before: export's ".NAME.tmp-PID" and render's "NAME.tmp".
    const std::string planted1 = dir / (".scene.json.tmp-" + std::to_string(::getpid()));
    const std::string planted2 = dir / "scene.json.tmp";
    hostile::fs::create_symlink(victim, planted1);
    hostile::fs::create_symlink(victim, planted2);
    REQUIRE(campath::saveSceneFile(scene, smallDocument()).ok);
    REQUIRE(campath::saveSceneFile(scene, smallDocument(1.0)).ok);
    const std::string png = dir / "frame_000000.png";
    hostile::fs::create_symlink(victim, png + ".tmp");
    REQUIRE(campath::writeFileAtomically(png, "not really a png").ok);
    CHECK(hostile::readAll(victim) == "precious\n");
    CHECK(hostile::isSymlink(planted1));
    CHECK(hostile::isSymlink(planted2));
    CHECK(hostile::isSymlink(png + ".tmp"));
    CHECK(hostile::readAll(png) == "not really a png");
    CHECK(*campath::loadSceneFile(scene).document == smallDocument(1.0));
}

TEST_CASE("hostile: saving through a symlink writes its target, keeps the link, the mode 0600 and a real .bak") {
    hostile::TempDir dir;
    hostile::fs::create_directories(dir.path / "real");
    const std::string target = dir / "real/target.json", link = dir / "link.json";
    REQUIRE(campath::saveSceneFile(target, smallDocument()).ok);
    REQUIRE(::chmod(target.c_str(), 0600) == 0);
    hostile::fs::create_symlink("real/target.json", link);  // relative, as people make them
    REQUIRE(campath::saveSceneFile(link, smallDocument(1.0)).ok);
    CHECK(hostile::isSymlink(link));
    CHECK(hostile::fs::read_symlink(link) == "real/target.json");
    CHECK(*campath::loadSceneFile(target).document == smallDocument(1.0));
    CHECK(hostile::modeOf(target) == 0600u);
    CHECK(hostile::isRegular(target + ".bak"));
    CHECK(hostile::modeOf(target + ".bak") == 0600u);
    CHECK(*campath::loadSceneFile(target + ".bak").document == smallDocument());
    CHECK_FALSE(hostile::fs::exists(hostile::fs::symlink_status(link + ".bak")));
    // A second save: the .bak is the previous version, still a regular file (not linked to the live one).
    REQUIRE(campath::saveSceneFile(link, smallDocument(2.0)).ok);
    CHECK(*campath::loadSceneFile(target + ".bak").document == smallDocument(1.0));
    CHECK(*campath::loadSceneFile(link).document == smallDocument(2.0));
    CHECK(hostile::modeOf(target) == 0600u);
    // A new file gets the mode asked for.
    campath::AtomicWriteOptions priv;
    priv.newFileMode = 0600;
    REQUIRE(campath::writeFileAtomically(dir / "new.json", "{}", priv).ok);
    CHECK(hostile::modeOf(dir / "new.json") == 0600u);
}

TEST_CASE("hostile: an existing device, FIFO or folder as output is refused and left as it was") {
    hostile::TempDir dir;
    std::string why;
    if (hostile::makeCharDevice(dir / "out.dev", why)) {
        const campath::AtomicWriteResult r = campath::writeFileAtomically(dir / "out.dev", "bytes");
        CHECK_FALSE(r.ok);
        CHECK(r.message.find("not a regular file") != std::string::npos);
        CHECK(hostile::isCharDevice(dir / "out.dev"));
    } else {
        hostile::skip("character device", why);
    }
    if (hostile::makeFifo(dir / "out.fifo", why)) {
        const std::optional<int> code = hostile::runWithTimeout(
            [&] { return campath::writeFileAtomically(dir / "out.fifo", "bytes").ok ? 1 : 0; }, 10.0);
        CHECK(code == std::optional<int>(0));
    } else {
        hostile::skip("FIFO", why);
    }
    hostile::fs::create_directories(dir.path / "folder.json");
    CHECK_FALSE(campath::saveSceneFile(dir / "folder.json", smallDocument()).ok);
    // Nothing was left behind by the refusals.
    std::size_t entries = 0;
    for (const auto& e : hostile::fs::directory_iterator(dir.path)) entries += e.path().filename().string()[0] == '.' ? 1 : 0;
    CHECK(entries == 0);
}

TEST_CASE("hostile: a full disk fails the save with the step and errno, keeps the old file and leaves no temporary") {
    hostile::SmallDisk disk;
    if (!disk.mounted) {
        hostile::skip("full disk (tmpfs of 64 KiB)", disk.why);
        return;
    }
    const std::string scene = disk / "scene.json";
    REQUIRE(campath::saveSceneFile(scene, smallDocument()).ok);
    std::mt19937_64 rng(13);
    const campath::Document big = testing::randomDocument(rng, 2000);  // ~0.8 MB
    const campath::SaveResult r = campath::saveSceneFile(scene, big);
    CHECK_FALSE(r.ok);
    CHECK(r.message.find("No space left on device") != std::string::npos);
    CHECK(r.message.find(scene) == 0);
    CHECK(*campath::loadSceneFile(scene).document == smallDocument());
    std::size_t temporaries = 0;
    for (const auto& e : hostile::fs::directory_iterator(disk.dir.path))
        temporaries += e.path().filename().string().find(".tmp-") != std::string::npos ? 1 : 0;
    CHECK(temporaries == 0);
}

TEST_CASE("hostile: a failed fchmod is reported as such, not as a failed fsync") {
    // As root fchmod of one's own new file never fails by itself: a child installs a seccomp
    // filter that makes fchmod fail with EPERM (what a file system without Unix modes does).
    hostile::TempDir dir;
    const std::string file = dir / "scene.json";
    hostile::writeText(file, "old");
    const std::optional<int> code = hostile::runWithTimeout([&] {
        if (!hostile::failSyscallWithEperm(SYS_fchmod)) return 2;
        const campath::AtomicWriteResult r = campath::writeFileAtomically(file, "new");
        if (r.ok) return 3;
        std::printf("fchmod refused: %s\n", r.message.c_str());
        std::fflush(stdout);
        return r.message.find("cannot set the file mode (fchmod): Operation not permitted") != std::string::npos &&
                       r.message.find("fsync") == std::string::npos
                   ? 0
                   : 4;
    }, 20.0);
    REQUIRE(code.has_value());
    if (*code == 2) {
        hostile::skip("failed fchmod", "seccomp filters are not available here");
        return;
    }
    CHECK(*code == 0);
    CHECK(hostile::readAll(file) == "old");
    for (const auto& e : hostile::fs::directory_iterator(dir.path))
        CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

// --- item 9: leftovers of a killed writer

TEST_CASE("hostile: removeStaleTemporaries removes a dead writer's temporaries only") {
    hostile::TempDir dir;
    const std::string dead = std::to_string(hostile::deadPid()), live = std::to_string(::getpid());
    const std::string staleNew = dir / (".scene.json.tmp-" + dead + "-a1B2c3");
    const std::string staleOld = dir / (".scene.json.tmp-" + dead);
    const std::string ours = dir / (".scene.json.tmp-" + live + "-x9Y8z7");
    const std::string otherFile = dir / (".other.json.tmp-" + dead + "-q1w2e3");
    const std::string plantedLink = dir / (".scene.json.tmp-" + dead + "-l1n2k3");
    const std::string notOurs = dir / ".scene.json.tmp-notapid";
    for (const std::string& p : {staleNew, staleOld, ours, otherFile, notOurs}) hostile::writeText(p, "partial");
    hostile::writeText(dir / "victim", "precious");
    hostile::fs::create_symlink(dir / "victim", plantedLink);
    CHECK(campath::temporaryFileOwner(".scene.json.tmp-123-abcdef") == 123);
    CHECK(campath::temporaryFileOwner(".scene.json.tmp-123") == 123);
    CHECK(campath::temporaryFileOwner("scene.json") == 0);
    CHECK(campath::temporaryFileOwner(".scene.json.tmp-abc") == 0);

    const std::vector<std::string> removed = campath::removeStaleTemporaries(dir.path.string(), "scene.json");
    CHECK(removed.size() == 2);
    CHECK_FALSE(hostile::fs::exists(staleNew));
    CHECK_FALSE(hostile::fs::exists(staleOld));
    CHECK(hostile::fs::exists(ours));       // a live process (this one) may still be writing it
    CHECK(hostile::fs::exists(otherFile));  // another file's, not asked for
    CHECK(hostile::isSymlink(plantedLink)); // never ours: left alone
    CHECK(hostile::fs::exists(notOurs));
    CHECK(hostile::readAll(dir / "victim") == "precious");
    // Without a name: every dead writer's temporary in the folder.
    CHECK(campath::removeStaleTemporaries(dir.path.string()).size() == 1);
    CHECK_FALSE(hostile::fs::exists(otherFile));
}

TEST_CASE("hostile: a save killed before its rename leaves a temporary named with its PID") {
    hostile::TempDir dir;
    const std::string scene = dir / "scene.json";
    // A child stops itself between write and rename is not reachable from outside; instead the
    // child's own temporary is observed: it carries the child's PID.
    const pid_t child = ::fork();
    if (child == 0) {
        for (;;) campath::saveSceneFile(scene, smallDocument());
    }
    std::string seen;
    for (int i = 0; i < 2000 && seen.empty(); ++i) {
        for (const auto& e : hostile::fs::directory_iterator(dir.path)) {
            const std::string name = e.path().filename().string();
            if (name.find(".tmp-") != std::string::npos) seen = name;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (seen.empty()) {
        hostile::skip("temporary name", "never caught the child between create and rename");
        return;
    }
    CHECK(campath::temporaryFileOwner(seen) == child);
    campath::removeStaleTemporaries(dir.path.string(), "scene.json");
    for (const auto& e : hostile::fs::directory_iterator(dir.path))
        CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}
