#include "export/kalibr.hpp"

#include "gyroprint/io/kalibr_writer.hpp"

namespace gp::ui {

QByteArray kalibrYaml(const Dataset& d) {
    std::vector<KalibrAxis> axes;
    int analysed = 0;
    const int n = int(d.recording.channels.size());
    for (int a = 0; a < n; ++a) {
        KalibrAxis axis{d.recording.channels[a].name, std::nullopt};
        std::shared_ptr<const EmdavResult> r =
            d.axisAnalysed(a) ? d.axis_results[a] : (a == d.analysed_axis ? d.result : nullptr);
        if (r && !r->levels.empty()) {
            axis.coefficients = r->levels[0].coefficients;
            ++analysed;
        }
        axes.push_back(std::move(axis));
    }
    if (analysed == 0) return {};
    std::vector<std::string> comments{
        d.from_session && !d.recording.source.empty() ? d.recording.source : d.path.toStdString(),
        "sensor: " + d.recording.label + "; level-0 (plain Allan variance) coefficients, " +
            d.analysed_with.describe().toStdString()};
    if (analysed < n) comments.push_back("axes not analysed yet: Analysis > Analyse all axes");
    return QByteArray::fromStdString(kalibr_imu_yaml(axes, d.recording.sample_rate_hz, comments));
}

}   // namespace gp::ui
