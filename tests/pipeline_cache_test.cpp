// The pipelines' cache on disk (src/gpu/pipeline_cache.h): its file's
// header and checks, and the commands with it, without it, and with a
// file that is corrupt, cut short or another device's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "pipeline_cache.h"
#include "run_illum.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

PipelineCacheFile::Identity someDevice() {
    PipelineCacheFile::Identity identity;
    identity.vendor = 0x10005;
    identity.device = 7;
    identity.driver = 0x1234;
    for (uint32_t i = 0; i < VK_UUID_SIZE; ++i) identity.uuid[i] = uint8_t(i * 11);
    identity.shaders = 0xfeedface;
    return identity;
}

TEST(PipelineCacheFile, DecodesWhatItEncodedForTheSameDeviceAndShadersOnly) {
    const PipelineCacheFile::Identity identity = someDevice();
    const std::vector<uint8_t> data = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const std::vector<uint8_t> file = PipelineCacheFile::encode(identity, data);
    std::string problem;
    bool otherShaders = true;
    EXPECT_EQ(PipelineCacheFile::decode(identity, file, problem, otherShaders), data);
    EXPECT_EQ(problem, "");
    EXPECT_FALSE(otherShaders);

    struct Case {
        const char* what;
        std::vector<uint8_t> file;
        PipelineCacheFile::Identity reader;
        std::string problem;
    };
    std::vector<uint8_t> cut(file.begin(), file.end() - 1), header(file.begin(), file.begin() + 20), flipped = file;
    flipped.back() ^= 1;
    std::vector<uint8_t> longer = file;
    longer.push_back(0);
    PipelineCacheFile::Identity otherDevice = identity, otherDriver = identity, otherUuid = identity;
    otherDevice.device = 8;
    otherDriver.driver = 0x1235;
    otherUuid.uuid[15] ^= 1;
    std::vector<uint8_t> notOurs = file;
    notOurs[0] = 'X';
    const std::vector<Case> cases = {
        {"cut short", cut, identity, "cut short or overlong"},
        {"only part of a header", header, identity, "shorter than its header"},
        {"a byte flipped", flipped, identity, "corrupt"},
        {"a byte more", longer, identity, "cut short or overlong"},
        {"another device", file, otherDevice, "from another device or driver"},
        {"another driver", file, otherDriver, "from another device or driver"},
        {"another pipelineCacheUUID", file, otherUuid, "from another device or driver"},
        {"another format", notOurs, identity, "not an illum pipeline cache"},
    };
    for (const Case& c : cases) {
        problem.clear();
        EXPECT_TRUE(PipelineCacheFile::decode(c.reader, c.file, problem, otherShaders).empty()) << c.what;
        EXPECT_EQ(problem.rfind(c.problem, 0), 0u) << c.what << ": " << problem;
        EXPECT_FALSE(otherShaders) << c.what;
    }
    // Other shaders: stale, replaced without a note.
    PipelineCacheFile::Identity rebuilt = identity;
    rebuilt.shaders ^= 1;
    problem.clear();
    EXPECT_TRUE(PipelineCacheFile::decode(rebuilt, file, problem, otherShaders).empty());
    EXPECT_EQ(problem, "");
    EXPECT_TRUE(otherShaders);
}

class PipelineCacheCommand : public testing::Test {
protected:
    void SetUp() override {
        dir_ = freshTestDirectory("pipeline_cache_");
        cacheHome_ = dir_ + "/cache";
    }
    // A small render into `output`, with XDG_CACHE_HOME in the test's folder.
    // Mesa's own shader cache, which follows XDG_CACHE_HOME too, stays where
    // it was (MESA_SHADER_CACHE_DIR is the folder it adds its own to), so
    // that each run does not compile from nothing.
    Outcome render(const std::string& output, std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"render", "builtin:default", "--size", "24x16", "--verbose", "--output",
                                         dir_ + "/" + output};
        args.insert(args.end(), extra.begin(), extra.end());
        const char* xdg = std::getenv("XDG_CACHE_HOME");
        const char* home = std::getenv("HOME");
        std::vector<std::string> env = {"XDG_CACHE_HOME=" + cacheHome_};
        if (xdg && *xdg) env.push_back(std::string("MESA_SHADER_CACHE_DIR=") + xdg);
        else if (home && *home) env.push_back(std::string("MESA_SHADER_CACHE_DIR=") + home + "/.cache");
        return runIllum(args, dir_, env);
    }
    std::vector<fs::path> cacheFiles() const {
        std::vector<fs::path> files;
        std::error_code error;
        for (const fs::directory_entry& entry : fs::directory_iterator(cacheHome_ + "/illum", error))
            files.push_back(entry.path());
        return files;
    }
    std::string bytes(const std::string& name) const { return slurp(dir_ + "/" + name); }
    static size_t notes(const std::string& err) {
        size_t n = 0;
        for (size_t at = 0; (at = err.find("illum: note: pipeline cache", at)) != std::string::npos; ++at) ++n;
        return n;
    }
    std::string dir_, cacheHome_;
};

TEST_F(PipelineCacheCommand, ASecondRunReadsTheFileAndEveryImageIsTheSame) {
    Outcome without = render("without.pfm", {"--no-pipeline-cache"});
    ASSERT_EQ(without.status, 0) << without.err;
    EXPECT_TRUE(cacheFiles().empty()) << "--no-pipeline-cache wrote a cache";

    Outcome first = render("first.pfm");
    ASSERT_EQ(first.status, 0) << first.err;
    ASSERT_EQ(cacheFiles().size(), 1u) << first.err;
    const fs::path file = cacheFiles()[0];
    EXPECT_EQ(file.filename().string().rfind("pipelines-", 0), 0u) << file;
    EXPECT_NE(first.err.find("pipeline cache: read: none yet at " + file.string()), std::string::npos) << first.err;

    Outcome second = render("second.pfm");
    ASSERT_EQ(second.status, 0) << second.err;
    EXPECT_NE(second.err.find("bytes from " + file.string()), std::string::npos) << second.err;
    EXPECT_EQ(notes(first.err) + notes(second.err), 0u) << first.err << second.err;
    EXPECT_EQ(bytes("first.pfm"), bytes("without.pfm"));
    EXPECT_EQ(bytes("second.pfm"), bytes("without.pfm"));
    // No temporary file is left beside it.
    EXPECT_EQ(cacheFiles().size(), 1u);
}

TEST_F(PipelineCacheCommand, ACorruptTruncatedOrForeignFileIsIgnoredWithOneNote) {
    Outcome reference = render("reference.pfm");
    ASSERT_EQ(reference.status, 0) << reference.err;
    ASSERT_EQ(cacheFiles().size(), 1u) << reference.err;
    const fs::path file = cacheFiles()[0];
    const std::string good = slurp(file.string());
    ASSERT_GT(good.size(), 60u);

    struct Case {
        const char* name;
        std::string contents;
        const char* problem;
    };
    std::string flipped = good, foreign = good;
    flipped.back() = char(flipped.back() ^ 0x5a);
    foreign[8] = char(foreign[8] ^ 1);  // the vendor id, the header's first field after the magic
    const std::vector<Case> cases = {
        {"corrupt", flipped, "corrupt"},
        {"truncated", good.substr(0, good.size() - 7), "cut short"},
        {"empty", "", "shorter than its header"},
        {"foreign", foreign, "from another device"},
    };
    for (const Case& c : cases) {
        std::ofstream(file, std::ios::binary | std::ios::trunc) << c.contents;
        const std::string output = std::string(c.name) + ".pfm";
        Outcome run = render(output);
        EXPECT_EQ(run.status, 0) << c.name << ": " << run.err;
        EXPECT_EQ(notes(run.err), 1u) << c.name << ": " << run.err;
        EXPECT_NE(run.err.find(file.string() + " ignored: " + c.problem), std::string::npos) << c.name << ": " << run.err;
        EXPECT_EQ(bytes(output), bytes("reference.pfm")) << c.name;
        // The run wrote a good file back in its place: the next one reads it without a note.
        Outcome next = render("next.pfm");
        EXPECT_EQ(next.status, 0) << c.name << ": " << next.err;
        EXPECT_EQ(notes(next.err), 0u) << c.name << ": " << next.err;
    }
}

}  // namespace
}  // namespace illum::test
