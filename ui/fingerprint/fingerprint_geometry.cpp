#include "fingerprint_geometry.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "fingerprint_view_state.hpp"

namespace gp::ui::fingerprint {

namespace {

// matplotlib's viridis sampled at 10 evenly spaced points.
constexpr std::array<std::array<double, 3>, 10> kViridis = {{
    {0x44 / 255.0, 0x01 / 255.0, 0x54 / 255.0},
    {0x48 / 255.0, 0x28 / 255.0, 0x78 / 255.0},
    {0x3e / 255.0, 0x49 / 255.0, 0x89 / 255.0},
    {0x31 / 255.0, 0x68 / 255.0, 0x8e / 255.0},
    {0x26 / 255.0, 0x82 / 255.0, 0x8e / 255.0},
    {0x1f / 255.0, 0x9e / 255.0, 0x89 / 255.0},
    {0x35 / 255.0, 0xb7 / 255.0, 0x79 / 255.0},
    {0x6e / 255.0, 0xce / 255.0, 0x58 / 255.0},
    {0xb5 / 255.0, 0xde / 255.0, 0x2b / 255.0},
    {0xfd / 255.0, 0xe7 / 255.0, 0x25 / 255.0},
}};

// ColorBrewer RdBu (reversed): blue for negative, white at 0, red for positive.
constexpr std::array<std::array<double, 3>, 7> kDiverging = {{
    {0x21 / 255.0, 0x66 / 255.0, 0xac / 255.0},
    {0x67 / 255.0, 0xa9 / 255.0, 0xcf / 255.0},
    {0xd1 / 255.0, 0xe5 / 255.0, 0xf0 / 255.0},
    {0xf7 / 255.0, 0xf7 / 255.0, 0xf7 / 255.0},
    {0xfd / 255.0, 0xdb / 255.0, 0xc7 / 255.0},
    {0xef / 255.0, 0x8a / 255.0, 0x62 / 255.0},
    {0xb2 / 255.0, 0x18 / 255.0, 0x2b / 255.0},
}};

template <std::size_t N>
void fillLut(vtkLookupTable* lut, const std::array<std::array<double, 3>, N>& stops) {
    constexpr int kEntries = 256;
    lut->SetNumberOfTableValues(kEntries);
    for (int i = 0; i < kEntries; ++i) {
        const double t = static_cast<double>(i) / (kEntries - 1) * (N - 1);
        const auto k = std::min<std::size_t>(static_cast<std::size_t>(t), N - 2);
        const double f = t - static_cast<double>(k);
        std::array<double, 3> c{};
        for (int j = 0; j < 3; ++j) c[j] = stops[k][j] * (1.0 - f) + stops[k + 1][j] * f;
        lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
    lut->SetNanColor(0.5, 0.5, 0.5, 1.0);
    lut->Build();
}

// One level's AV curve as polylines (split at NaN gaps), lifted by zoff above the surface.
void levelPolyline(const ViewState& s, int l, vtkPoints* p, vtkCellArray* lines, double zoff) {
    std::vector<vtkIdType> run;
    auto flush = [&] {
        if (run.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
        run.clear();
    };
    for (int i = 0; i < s.taus(); ++i) {
        const double v = s.value(l, i);
        if (!std::isfinite(v)) {
            flush();
            continue;
        }
        run.push_back(p->InsertNextPoint(s.X(s.data.log10_tau[i]), s.Y(l), s.Z(v) + zoff));
    }
    flush();
}

}   // namespace

vtkSmartPointer<vtkPolyData> surfaceGeometry(const ViewState& s) {
    const auto& d = s.data;
    const int n = s.taus();
    const int L = d.levels;
    std::vector<vtkIdType> id(static_cast<std::size_t>(L) * n, -1);
    vtkNew<vtkPoints> pts;
    vtkNew<vtkDoubleArray> scal;
    scal->SetName("log10_avar");
    for (int l = 0; l < L; ++l)
        for (int i = 0; i < n; ++i) {
            const double v = s.value(l, i);
            if (!std::isfinite(v)) continue;
            id[static_cast<std::size_t>(l) * n + i] =
                pts->InsertNextPoint(s.X(d.log10_tau[i]), s.Y(l), s.Z(v));
            scal->InsertNextValue(v);
        }
    vtkNew<vtkCellArray> polys;
    for (int l = 0; l + 1 < L; ++l)
        for (int i = 0; i + 1 < n; ++i) {
            const std::array<vtkIdType, 4> q = {id[static_cast<std::size_t>(l) * n + i],
                                                id[static_cast<std::size_t>(l) * n + i + 1],
                                                id[static_cast<std::size_t>(l + 1) * n + i + 1],
                                                id[static_cast<std::size_t>(l + 1) * n + i]};
            std::array<vtkIdType, 4> ok{};
            int m = 0;
            for (auto v : q)
                if (v >= 0) ok[m++] = v;
            if (m >= 3) polys->InsertNextCell(m, ok.data());
        }
    auto surf = vtkSmartPointer<vtkPolyData>::New();
    surf->SetPoints(pts);
    surf->SetPolys(polys);
    surf->GetPointData()->SetScalars(scal);
    return surf;
}

vtkSmartPointer<vtkPolyData> levelCurvesGeometry(const ViewState& s, int first, int last,
                                                 double lift) {
    vtkNew<vtkPoints> p;
    vtkNew<vtkCellArray> lines;
    for (int l = std::max(0, first); l <= std::min(last, s.data.levels - 1); ++l)
        levelPolyline(s, l, p, lines, lift);
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(p);
    pd->SetLines(lines);
    return pd;
}

vtkSmartPointer<vtkPolyData> ridgeGeometry(const ViewState& s, double lift) {
    auto ridge = s.data.ridge;
    std::sort(ridge.begin(), ridge.end());
    vtkNew<vtkPoints> p;
    std::vector<vtkIdType> run;
    for (const auto& [lvl, lt] : ridge) {
        const double z = s.surfaceZ(lvl, lt);
        if (!std::isfinite(z) || !std::isfinite(lt)) continue;
        run.push_back(p->InsertNextPoint(s.X(lt), s.Y(lvl), z + lift));
    }
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(p);
    if (run.size() >= 2) {
        vtkNew<vtkCellArray> lines;
        lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
        pd->SetLines(lines);
    }
    return pd;
}

vtkSmartPointer<vtkLookupTable> colorMap(bool diverging, double lo, double hi) {
    auto lut = vtkSmartPointer<vtkLookupTable>::New();
    if (diverging)
        fillLut(lut.GetPointer(), kDiverging);
    else
        fillLut(lut.GetPointer(), kViridis);
    lut->SetTableRange(lo, hi);
    lut->SetRange(lo, hi);
    return lut;
}

}   // namespace gp::ui::fingerprint
