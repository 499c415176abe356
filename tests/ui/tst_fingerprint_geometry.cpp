// The fingerprint's geometry builders without a renderer: the surface has one point per finite
// AV sample and a quad per full grid cell (a triangle where one corner is missing), curves split
// at NaN gaps, and the ridge runs through the surface in level order.
#include <QtTest>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <limits>

#include "fingerprint/fingerprint_geometry.hpp"
#include "fingerprint/fingerprint_view_state.hpp"

using namespace gp::ui;
using namespace gp::ui::fingerprint;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// 3 levels x 4 taus, world = data (unit scales, zero offsets); level 1 has a hole at tau 2.
ViewState grid() {
    ViewState s;
    s.hasData = true;
    s.data.log10_tau = {0, 1, 2, 3};
    s.data.levels = 3;
    s.data.log10_avar = {-1, -2, -3,   -4,   //
                         -2, -3, kNan, -5,   //
                         -3, -4, -5,   -6};
    return s;
}

}   // namespace

class TestFingerprintGeometry : public QObject {
    Q_OBJECT
private slots:
    void surfaceSkipsMissingSamples() {
        const ViewState s = grid();
        auto pd = surfaceGeometry(s);
        QCOMPARE(pd->GetNumberOfPoints(), vtkIdType(11));   // 12 samples, one NaN
        // 2 x 3 cells: the two touching the hole lose a corner and become triangles.
        QCOMPARE(pd->GetNumberOfPolys(), vtkIdType(6));
        int triangles = 0;
        auto* polys = pd->GetPolys();
        polys->InitTraversal();
        vtkNew<vtkIdList> ids;
        while (polys->GetNextCell(ids)) triangles += ids->GetNumberOfIds() == 3 ? 1 : 0;
        QCOMPARE(triangles, 4);   // the hole is a corner of four cells
        auto* scalars = pd->GetPointData()->GetScalars();
        QVERIFY(scalars);
        QCOMPARE(QString::fromLatin1(scalars->GetName()), QStringLiteral("log10_avar"));
        double p[3];
        pd->GetPoint(0, p);
        QCOMPARE(p[2], -1.0);
        QCOMPARE(scalars->GetTuple1(0), -1.0);
    }

    void curvesSplitAtGaps() {
        const ViewState s = grid();
        auto all = levelCurvesGeometry(s, 0, 2, 0.5);
        // Level 0 and 2 are one polyline each, level 1 breaks at its hole: runs of 2 and 1
        // samples, and a single sample is not a line.
        QCOMPARE(all->GetNumberOfLines(), vtkIdType(3));
        auto one = levelCurvesGeometry(s, 2, 2, 0.5);
        QCOMPARE(one->GetNumberOfLines(), vtkIdType(1));
        QCOMPARE(one->GetNumberOfPoints(), vtkIdType(4));
        double p[3];
        one->GetPoint(3, p);
        QCOMPARE(p[0], 3.0);
        QCOMPARE(p[1], 2.0);
        QCOMPARE(p[2], -6.0 + 0.5);   // lifted above the surface
        QCOMPARE(levelCurvesGeometry(s, 3, 5, 0)->GetNumberOfPoints(), vtkIdType(0));
    }

    void ridgeFollowsTheSurfaceInLevelOrder() {
        ViewState s = grid();
        s.data.ridge = {{2, 1.5}, {0, 0.5}, {1, kNan}};
        auto pd = ridgeGeometry(s, 0.25);
        QCOMPARE(pd->GetNumberOfPoints(), vtkIdType(2));   // the NaN entry is dropped
        QCOMPARE(pd->GetNumberOfLines(), vtkIdType(1));
        double p[3];
        pd->GetPoint(0, p);   // level 0 first: halfway between -1 and -2
        QCOMPARE(p[1], 0.0);
        QCOMPARE(p[2], -1.5 + 0.25);
        pd->GetPoint(1, p);
        QCOMPARE(p[1], 2.0);
        QCOMPARE(p[2], -4.5 + 0.25);
        s.data.ridge = {{0, 0.5}};
        QCOMPARE(ridgeGeometry(s, 0)->GetNumberOfLines(), vtkIdType(0));   // one point, no line
    }

    void colorMapSpansTheRange() {
        auto lut = colorMap(false, -3, 1);
        double r[2];
        lut->GetTableRange(r);
        QCOMPARE(r[0], -3.0);
        QCOMPARE(r[1], 1.0);
        double lo[3], hi[3];
        lut->GetColor(-3, lo);
        lut->GetColor(1, hi);
        QVERIFY(hi[1] > lo[1]);   // viridis: dark purple to yellow
        auto div = colorMap(true, -1, 1);
        double mid[3];
        div->GetColor(0, mid);
        QVERIFY(mid[0] > 0.9 && mid[1] > 0.9 && mid[2] > 0.9);   // white at 0
    }
};

QTEST_GUILESS_MAIN(TestFingerprintGeometry)
#include "tst_fingerprint_geometry.moc"
