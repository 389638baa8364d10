// The benchmark's own correctness at a small size: what it writes is
// well-formed and says what it measured. No test here asserts a time.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <unistd.h>

#include "bench.h"
#include "run_illum.h"

namespace illum::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::string field;
        bool quoted = false;
        for (size_t i = 0; i < line.size(); ++i) {
            char c = line[i];
            if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
            else if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) fields.push_back(field), field.clear();
            else field += c;
        }
        fields.push_back(field);
        rows.push_back(fields);
    }
    return rows;
}

TEST(Bench, SmallSweepWritesWellFormedCsvJsonAndSvg) {
    std::string dir = testing::TempDir() + "/bench_" + std::to_string(::getpid());
    fs::create_directories(dir);
    std::string command = std::string("'") + ILLUM_EXECUTABLE + "' bench builtin:city?blocks=3\\&detail=8 --lights 4,64 " +
                          "--shading gouraud,phong --culling none,tiled --size 64x48 --frames 3 --warmup 1 --validation --quiet " +
                          "--csv " + dir + "/b.csv --json " + dir + "/b.json --plot " + dir + "/b.svg >" + dir +
                          "/out.txt 2>" + dir + "/err.txt";
    ASSERT_EQ(std::system(command.c_str()), 0) << slurp(dir + "/err.txt");
    EXPECT_EQ(slurp(dir + "/err.txt"), "") << "--quiet: no progress";
    EXPECT_EQ(slurp(dir + "/out.txt").find("--warmup 0"), std::string::npos) << "the note is --warmup 0's only";

    // CSV: the documented header, then one row per combination and pass.
    auto rows = parseCsv(slurp(dir + "/b.csv"));
    ASSERT_FALSE(rows.empty());
    std::vector<std::string> expected = {"device", "scene", "width", "height", "triangles", "shading", "culling",
                                         "lights", "pass", "frames", "median_ms", "min_ms", "max_ms",
                                         "mean_lights_per_pixel", "max_lights_per_pixel"};
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(rows[0].at(i), expected[i]);
    EXPECT_EQ(rows[0][rows[0].size() - 4], "shadows");
    EXPECT_EQ(rows[0][rows[0].size() - 3], "gbuffer");
    EXPECT_EQ(rows[0][rows[0].size() - 2], "rays_per_pixel");
    EXPECT_EQ(rows[0].back(), "rays_per_second");
    // (gouraud, phong) x (none, tiled) x 2 counts x 4 passes
    ASSERT_EQ(rows.size(), 1u + 4 * 2 * 4);
    for (size_t r = 1; r < rows.size(); ++r) {
        ASSERT_EQ(rows[r].size(), rows[0].size()) << r;
        double median = std::stod(rows[r][10]), lo = std::stod(rows[r][11]), hi = std::stod(rows[r][12]);
        EXPECT_LE(lo, median);
        EXPECT_LE(median, hi);
        EXPECT_GE(lo, 0.0);
        double mean = std::stod(rows[r][13]);
        uint32_t lights = uint32_t(std::stoul(rows[r][7])), most = uint32_t(std::stoul(rows[r][14]));
        EXPECT_GE(mean, 0.0);
        EXPECT_LE(mean, double(lights) + 1e-9);
        EXPECT_LE(most, lights);
        EXPECT_GE(double(most) + 1e-9, mean);
        EXPECT_EQ(rows[r][2], "64");
        EXPECT_EQ(rows[r][rows[r].size() - 4], "off");  // no --shadows: the procedural lights cast none
        // The default, auto: each method's faster layout (the city is untextured: Gouraud's colours are rasterised).
        EXPECT_EQ(rows[r][rows[r].size() - 3], rows[r][5] == "flat" ? "visibility" : "attributes");
        EXPECT_EQ(rows[r][rows[r].size() - 2], "0.0000");  // rays: Whitted's only
        EXPECT_EQ(rows[r].back(), "0.0000");
        if (rows[r][8] == "cull" && (rows[r][6] == "none" || rows[r][5] == "gouraud")) {
            EXPECT_EQ(median, 0.0);  // no cull pass ran: written as 0 (Gouraud culls in its light pass)
        }
    }

    nlohmann::json doc = nlohmann::json::parse(slurp(dir + "/b.json"));
    EXPECT_EQ(doc["rows"].size(), rows.size() - 1);
    EXPECT_EQ(doc["width"], 64);
    EXPECT_EQ(doc["settings"]["frames"], 3);
    EXPECT_FALSE(doc["device"].get<std::string>().empty());
    EXPECT_EQ(doc["settings"]["ranges"].size(), 2u);
    EXPECT_FALSE(doc["notes"].empty());  // says how Gouraud culls

    std::string svg = slurp(dir + "/b.svg");
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    size_t lines = 0;
    for (size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++lines;
    EXPECT_EQ(lines, 8u);  // one per method and culling mode in each of the two panels

    std::string table = slurp(dir + "/out.txt");
    EXPECT_NE(table.find("lights/px"), std::string::npos);
    EXPECT_NE(table.find("note: gouraud"), std::string::npos);
}

// The chart reads at a glance: both axes titled, the x axis over the
// counts measured only, a tick at each, and a title inside the view box
// that names a glTF file by its name, however long its path.
TEST(Bench, TheChartHasAxisTitlesTheDatasRangeATitleThatFitsAndAPerLightPanel) {
    for (const std::string& scene :
         {std::string("builtin:city"),
          std::string("/a/rather/long/folder/of/models/that/goes/on/and/on/") + std::string(60, 'x') + "/DamagedHelmet.gltf"}) {
        SCOPED_TRACE(scene);
        BenchReport report;
        report.device = "llvmpipe (LLVM 15.0.6, 256 bits)";
        report.scene = scene;
        report.width = 1280;
        report.height = 720;
        for (uint32_t lights : {1u, 16u, 256u, 1024u})
            for (Culling culling : {Culling::None, Culling::Tiled}) {
                double shadeMs = lights * (culling == Culling::Tiled ? 0.01 : 0.1), cullMs = culling == Culling::Tiled ? 1.0 : 0.0;
                for (auto [pass, ms] : {std::pair<const char*, double>{"gbuffer", 10.0}, {"cull", cullMs}, {"shade", shadeMs},
                                        {"total", 10.0 + cullMs + shadeMs}})
                    report.rows.push_back({Shading::Phong, culling, GBuffer::Attributes, lights, pass, 5, ms, ms, ms, 1.0, 1, 12.0});
            }
        std::string svg = benchSvg(report);
        EXPECT_NE(svg.find(">GPU time per frame, ms (log scale)</text>"), std::string::npos);
        EXPECT_NE(svg.find(">lights (log scale"), std::string::npos);
        // The x ticks: the counts measured, and no decade past them.
        std::set<std::string> ticks;
        std::regex tick(R"(text-anchor="middle">([0-9]+)</text>)");
        for (auto m = std::sregex_iterator(svg.begin(), svg.end(), tick); m != std::sregex_iterator(); ++m)
            ticks.insert((*m)[1]);
        EXPECT_EQ(ticks, (std::set<std::string>{"1", "16", "256", "1024"}));
        // The title, and under it the subtitle: within the width at its widest
        // characters, with the file's name in it.
        EXPECT_NE(svg.find(">GPU time per frame against lights</text>"), std::string::npos);
        std::smatch title;
        ASSERT_TRUE(std::regex_search(svg, title, std::regex(R"(class="subtitle"[^>]*>([^<]*)</text>)")));
        EXPECT_LE(10.0 + double(title[1].length()) * kSubtitleCharacterWidth, 820.0) << title[1];
        EXPECT_NE(title[1].str().find(scene.rfind("builtin:", 0) == 0 ? scene : "DamagedHelmet.gltf"), std::string::npos)
            << title[1];
        EXPECT_EQ(title[1].str().find("/a/rather"), std::string::npos) << title[1];
        EXPECT_NE(svg.find(">phong, tiled culling</text>"), std::string::npos);
        EXPECT_NE(svg.find(">phong, no culling</text>"), std::string::npos);
        // The second panel: cull + shade per pixel of the 1280x720 image and
        // light, which is 0.1 ms / 921,600 = 0.1085 ns for the plain loop at
        // every count, and (1 + 0.01 N) ms / (921,600 N) for the tiled one.
        EXPECT_NE(svg.find(">cull + shade, ns per pixel-light (log scale)</text>"), std::string::npos);
        EXPECT_NE(svg.find("<title>phong, no culling, 1024 lights: 0.108507 ns per pixel-light</title>"), std::string::npos);
        EXPECT_NE(svg.find("<title>phong, tiled culling, 16 lights: 0.0786675 ns per pixel-light</title>"), std::string::npos);
        EXPECT_NE(svg.find("<title>phong, tiled culling, 16 lights: 11.16 ms</title>"), std::string::npos);
    }
}

// Progress, piped: a line per finished combination and no carriage
// returns; --warmup 0 gets its note. (--quiet's silence: the test above.)
TEST(Bench, ProgressIsALinePerCombinationWherePiped) {
    std::string dir = testing::TempDir() + "/bench_progress_" + std::to_string(::getpid());
    fs::create_directories(dir);
    std::string command = std::string("'") + ILLUM_EXECUTABLE + "' bench builtin:city?blocks=2\\&detail=6 --lights 2,8 " +
                          "--culling none --size 32x24 --frames 2 --warmup 0 --light-range 1 >" + dir + "/out.txt 2>" +
                          dir + "/err.txt";
    ASSERT_EQ(std::system(command.c_str()), 0) << slurp(dir + "/err.txt");
    std::string out = slurp(dir + "/out.txt"), err = slurp(dir + "/err.txt");
    EXPECT_EQ(err.find('\r'), std::string::npos) << err;
    EXPECT_NE(err.find("bench 1/2"), std::string::npos) << err;
    EXPECT_NE(err.find("bench 2/2"), std::string::npos) << err;
    EXPECT_NE(err.find("ms a frame"), std::string::npos) << err;
    EXPECT_NE(out.find("note: --warmup 0: each combination's first timed frame"), std::string::npos) << out;
}

// --gbuffer measures each layout: a row per layout, named in the gbuffer column and the table.
TEST(Bench, MeasuresEachGBufferLayout) {
    std::string dir = testing::TempDir() + "/bench_layouts_" + std::to_string(::getpid());
    fs::create_directories(dir);
    std::string command = std::string("'") + ILLUM_EXECUTABLE + "' bench builtin:city?blocks=2\\&detail=6 --lights 4 " +
                          "--shading phong --culling none --gbuffer visibility,attributes --size 48x32 --frames 2 " +
                          "--warmup 1 --validation --csv " + dir + "/b.csv >" + dir + "/out.txt 2>" + dir + "/err.txt";
    ASSERT_EQ(std::system(command.c_str()), 0) << slurp(dir + "/err.txt");
    auto rows = parseCsv(slurp(dir + "/b.csv"));
    ASSERT_EQ(rows.size(), 1u + 2 * 4);  // two layouts x 4 passes
    std::map<std::string, size_t> byLayout;
    for (size_t r = 1; r < rows.size(); ++r) ++byLayout[rows[r][rows[r].size() - 3]];
    EXPECT_EQ(byLayout["visibility"], 4u);
    EXPECT_EQ(byLayout["attributes"], 4u);
    std::string table = slurp(dir + "/out.txt");
    EXPECT_NE(table.find("attributes"), std::string::npos);
    EXPECT_NE(table.find("visibility"), std::string::npos);
}

TEST(Bench, BadFlagsAreUsageErrors) {
    for (const char* args : {"--culling clustered", "--lights 0", "--plot x.png", "--light-range -1", "--frames 0"}) {
        std::string command = std::string("'") + ILLUM_EXECUTABLE + "' bench " + args + " >/dev/null 2>&1";
        int raw = std::system(command.c_str());
        EXPECT_EQ(WEXITSTATUS(raw), 2) << args;
    }
}

}  // namespace
}  // namespace illum::test
