// Intensity profiles along one image row: the reference's values for each
// shading method, as CSV and as an SVG line chart with the triangle edges
// the row crosses marked.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "explain.h"
#include "gpu_types.h"

namespace illum {
namespace {

double channelOf(const glm::dvec3& rgb, Channel channel) {
    switch (channel) {
        case Channel::Luminance: return luminance(rgb);
        case Channel::Red: return rgb.r;
        case Channel::Green: return rgb.g;
        case Channel::Blue: return rgb.b;
    }
    return 0.0;
}

const char* channelLabel(Channel channel) {
    switch (channel) {
        case Channel::Luminance: return "luminance, 0.2126 R + 0.7152 G + 0.0722 B";
        case Channel::Red: return "red";
        case Channel::Green: return "green";
        case Channel::Blue: return "blue";
    }
    return "";
}

// A step of 1, 2 or 5 times a power of ten giving about `count` intervals over `span`.
double niceStep(double span, int count) {
    double raw = span / count, power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= raw) return m * power;
    return 10.0 * power;
}

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

// Whether the visible triangle changes between pixels x - 1 and x.
bool edgeBefore(const RowProfile& p, size_t x) { return x > 0 && p.triangleIds[x] != p.triangleIds[x - 1]; }

}  // namespace

RowProfile rowProfile(const Scene& scene, const RenderSettings& settings, const std::vector<Shading>& shadings,
                      uint32_t row, const std::vector<uint32_t>& triangleIds) {
    RowProfile profile{row, settings, shadings, triangleIds, {}};
    reference::MipChains chains = reference::mipChains(scene);
    const bool materialInputs = needsMaterialInputs(scene);
    for (Shading shading : shadings) {
        RenderSettings method = settings;
        method.shading = shading;
        std::vector<glm::dvec3> values;
        for (uint32_t x = 0; x < settings.width; ++x)
            values.push_back(reference::explainPixel(scene, chains, method, materialInputs, x, row, triangleIds[x], false).value);
        profile.values.push_back(std::move(values));
    }
    return profile;
}

std::string rowProfileCsv(const RowProfile& p) {
    std::ostringstream out;
    out.precision(9);
    out << "x,y,triangle,edge";
    for (Shading s : p.shadings)
        for (const char* c : {"r", "g", "b", "luminance"}) out << ',' << shadingName(s) << '_' << c;
    out << '\n';
    for (size_t x = 0; x < p.triangleIds.size(); ++x) {
        out << x << ',' << p.row << ',';
        // Empty: background. A point or a line: its kind and its (first) vertex.
        const uint32_t id = p.triangleIds[x];
        if (id & ILLUM_ID_POINT) out << "point " << (id & ILLUM_ID_VERTEX_MASK);
        else if (id & ILLUM_ID_LINE) out << "line " << (id & ILLUM_ID_VERTEX_MASK);
        else if (id != 0) out << id - 1;
        out << ',' << (edgeBefore(p, x) ? 1 : 0);
        for (const std::vector<glm::dvec3>& values : p.values) {
            const glm::dvec3& v = values[x];
            out << ',' << v.r << ',' << v.g << ',' << v.b << ',' << luminance(v);
        }
        out << '\n';
    }
    return out.str();
}

std::string rowProfileSvg(const RowProfile& p, Channel channel, const std::string& title) {
    const double W = 960, H = 480, left = 80, right = 130, top = 50, bottom = 60;
    const double width = double(p.triangleIds.size());
    double high = 0.0, low = 0.0;
    for (const std::vector<glm::dvec3>& values : p.values)
        for (size_t x = 0; x < values.size(); ++x)
            if (p.triangleIds[x] != 0) {
                high = std::max(high, channelOf(values[x], channel));
                low = std::min(low, channelOf(values[x], channel));
            }
    if (!(high > low)) high = low + 1.0;
    double yStep = niceStep(high - low, 5);
    // Headroom of 3% at least, so that no line runs along the frame.
    double y0 = std::floor(low / yStep) * yStep, y1 = std::ceil((high + 0.03 * (high - low)) / yStep) * yStep;
    auto px = [&](double x) { return left + (x + 0.5) / width * (W - left - right); };
    auto py = [&](double y) { return H - bottom - (y - y0) / (y1 - y0) * (H - top - bottom); };

    std::ostringstream svg;
    svg.precision(6);
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">" << escaped(title) << "</text>\n";
    // Triangle edges the row crosses: where the visible triangle changes.
    for (size_t x = 1; x < p.triangleIds.size(); ++x)
        if (edgeBefore(p, x))
            svg << "<line x1=\"" << px(double(x) - 0.5) << "\" y1=\"" << top << "\" x2=\"" << px(double(x) - 0.5)
                << "\" y2=\"" << H - bottom << "\" stroke=\"#bbb\" stroke-dasharray=\"3,3\"/>\n";
    for (double y = y0; y <= y1 + 1e-9 * yStep; y += yStep)
        svg << "<line x1=\"" << left << "\" y1=\"" << py(y) << "\" x2=\"" << W - right << "\" y2=\"" << py(y)
            << "\" stroke=\"#eee\"/><text x=\"" << left - 6 << "\" y=\"" << py(y) + 4 << "\" text-anchor=\"end\">"
            << std::round(y / yStep) * yStep << "</text>\n";
    double xStep = std::max(1.0, niceStep(width, 8));
    for (double x = 0; x < width; x += xStep)
        svg << "<text x=\"" << px(x) << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\">" << x << "</text>\n";
    svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\""
        << H - top - bottom << "\" fill=\"none\" stroke=\"#444\"/>\n";
    svg << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 18
        << "\" text-anchor=\"middle\">pixel x along row " << p.row << " (pixel centres; dashed: a triangle edge)</text>\n";
    svg << "<text transform=\"translate(18," << (top + H - bottom) / 2
        << ") rotate(-90)\" text-anchor=\"middle\">linear intensity I (" << channelLabel(channel) << ")</text>\n";
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
    for (size_t m = 0; m < p.values.size(); ++m) {
        const char* colour = colours[size_t(p.shadings[m]) % 3];
        // One polyline per run of covered pixels: the background is no surface.
        std::string points;
        auto flush = [&] {
            if (!points.empty())
                svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"" << points
                    << "\"/>\n";
            points.clear();
        };
        for (size_t x = 0; x < p.values[m].size(); ++x) {
            if (p.triangleIds[x] == 0) {
                flush();
                continue;
            }
            std::ostringstream point;
            point.precision(6);
            point << px(double(x)) << ',' << py(channelOf(p.values[m][x], channel)) << ' ';
            points += point.str();
        }
        flush();
        double ly = top + 20 * double(m) + 10;
        svg << "<line x1=\"" << W - right + 10 << "\" y1=\"" << ly - 4 << "\" x2=\"" << W - right + 34 << "\" y2=\""
            << ly - 4 << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/><text x=\"" << W - right + 40 << "\" y=\""
            << ly << "\">" << shadingName(p.shadings[m]) << "</text>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

}  // namespace illum
