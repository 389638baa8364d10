// The benchmark's own correctness at a small size: what it writes is
// well-formed and says what it measured. No test here asserts a time.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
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
                          "--shading gouraud,phong --culling none,tiled --size 64x48 --frames 3 --warmup 1 --validation " +
                          "--csv " + dir + "/b.csv --json " + dir + "/b.json --plot " + dir + "/b.svg >" + dir +
                          "/out.txt 2>" + dir + "/err.txt";
    ASSERT_EQ(std::system(command.c_str()), 0) << slurp(dir + "/err.txt");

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
    EXPECT_EQ(lines, 4u);  // one per method and culling mode

    std::string table = slurp(dir + "/out.txt");
    EXPECT_NE(table.find("lights/px"), std::string::npos);
    EXPECT_NE(table.find("note: gouraud"), std::string::npos);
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
