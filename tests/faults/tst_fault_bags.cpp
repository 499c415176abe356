// Fault injection: ROS 2 bags as recorders leave them. A split bag of many files without a
// file list reads in recording order (_2 before _10); batch takes --topic for bags with several
// Imu topics; a file-compressed standalone .mcap.zstd and --topic on a file that is not a bag
// are refused with what to do.
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include "../core/rosbag/bag_fixtures.hpp"
#include "fault_support.hpp"

using namespace gp::fault;

namespace {

const std::string kImu = "sensor_msgs/msg/Imu";

// An MCAP of `v` on `topics` (every message on each), in one zstd chunk.
bagfx::Bytes mcap_of(const std::vector<bagfx::Imu>& v, const std::vector<std::string>& topics) {
    bagfx::McapWriter w;
    std::vector<std::uint16_t> ids;
    for (const auto& t : topics) ids.push_back(w.channel(t, kImu));
    w.begin_chunk(bagfx::McapWriter::Compression::Zstd);
    for (const auto& m : v)
        for (auto id : ids) w.message(id, std::uint64_t(bagfx::stamp_ns(m)), bagfx::imu_cdr(m));
    w.end_chunk();
    return w.finish();
}

// zstd as streaming encoders write it: no frame content size.
bagfx::Bytes zstd_streaming(const bagfx::Bytes& in) {
    ZSTD_CCtx* c = ZSTD_createCCtx();
    ZSTD_CCtx_setParameter(c, ZSTD_c_contentSizeFlag, 0);
    bagfx::Bytes out(ZSTD_compressBound(in.size()));
    ZSTD_inBuffer ib{in.data(), in.size(), 0};
    ZSTD_outBuffer ob{out.data(), out.size(), 0};
    while (ZSTD_compressStream2(c, &ob, &ib, ZSTD_e_end) != 0) {}
    ZSTD_freeCCtx(c);
    out.resize(ob.pos);
    return out;
}

// Three concatenated frames, as parallel encoders (pzstd, zstd -T) write them.
bagfx::Bytes zstd_frames(const bagfx::Bytes& in) {
    bagfx::Bytes out;
    const std::size_t third = in.size() / 3;
    for (std::size_t b = 0; b < in.size(); b += third) {
        const std::size_t n = std::min(third, in.size() - b);
        bagfx::Bytes f(ZSTD_compressBound(n));
        f.resize(ZSTD_compress(f.data(), f.size(), in.data() + b, n, 3));
        out.insert(out.end(), f.begin(), f.end());
    }
    return out;
}

bagfx::Bytes mcap_encoded(const std::vector<bagfx::Imu>& v,
                          const std::function<bagfx::Bytes(const bagfx::Bytes&)>& enc,
                          std::uint64_t declared = 0) {
    bagfx::McapWriter w;
    w.zstd_encoder = enc;
    w.declared_uncompressed_size = declared;
    const auto id = w.channel("/imu", kImu);
    w.begin_chunk(bagfx::McapWriter::Compression::Zstd);
    for (const auto& m : v) w.message(id, std::uint64_t(bagfx::stamp_ns(m)), bagfx::imu_cdr(m));
    w.end_chunk();
    return w.finish();
}

}   // namespace

class FaultBags : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;

    std::string path(const QString& name) const { return tmp.filePath(name).toStdString(); }

private slots:
    void initTestCase() { QVERIFY(tmp.isValid()); }

    // 12 files, no file list: name order would put _10 and _11 before _2.
    void splitBagNaturalOrder() {
        const auto v = bagfx::imu_series(1200, 200);
        QDir(tmp.path()).mkpath("split");
        QDir(tmp.path()).mkpath("whole");
        for (int k = 0; k < 12; ++k) {
            const std::vector<bagfx::Imu> part(v.begin() + k * 100, v.begin() + (k + 1) * 100);
            bagfx::write_file(path(QString("split/split_%1.mcap").arg(k)), mcap_of(part, {"/imu"}));
        }
        // metadata.yaml without relative_file_paths (as some converters write it).
        write_file(tmp.filePath("split/metadata.yaml"),
                   "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n");
        bagfx::write_file(path("whole/whole.mcap"), mcap_of(v, {"/imu"}));
        const Run split = cli({"noise", tmp.filePath("split"), "--format", "csv"});
        const Run whole = cli({"noise", tmp.filePath("whole/whole.mcap"), "--format", "csv"});
        QVERIFY2(split.status == 0, split.err.constData());
        QVERIFY2(whole.status == 0, whole.err.constData());
        QCOMPARE(split.out, whole.out);
    }

    // A bag with two Imu topics beside a CSV: --topic picks the bag's topic, the CSV reads as usual.
    void batchTopic() {
        QDir(tmp.path()).mkpath("bench");
        const auto v = bagfx::imu_series(2000, 200);
        bagfx::write_file(path("bench/two.mcap"), mcap_of(v, {"/imu/a", "/imu/b"}));
        write_file(tmp.filePath("bench/rec.csv"), recording_text(2000, 4));
        const QString out = tmp.filePath("bench_out");
        const Run none = cli({"batch", tmp.filePath("bench"), "--output", out, "--no-results"});
        QCOMPARE(none.status, 0);
        QVERIFY2(read_all(out + "/summary.csv").contains("choose one with --topic"),
                 none.err.constData());
        const Run r = cli(
            {"batch", tmp.filePath("bench"), "--output", out, "--topic", "/imu/b", "--no-results"});
        QVERIFY2(r.status == 0, r.err.constData());
        const QByteArray summary = read_all(out + "/summary.csv");
        QVERIFY2(!summary.contains(",error,"), summary.constData());
        QCOMPARE(summary.count(",ok,"), 4);   // three bag axes, one CSV axis
    }

    void compressedStandalone_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("magic");
        QTest::newRow("mcap.zstd") << "run.mcap.zstd" << QByteArray("\x28\xb5\x2f\xfd", 4);
        QTest::newRow("db3.zstd") << "run.db3.zstd" << QByteArray("\x28\xb5\x2f\xfd", 4);
        QTest::newRow("mcap.lz4") << "run.mcap.lz4" << QByteArray("\x04\x22\x4d\x18", 4);
    }

    void compressedStandalone() {
        QFETCH(QString, name);
        QFETCH(QByteArray, magic);
        const QString f = write_file(tmp.filePath(name), magic + QByteArray(200, '\x5a'));
        const Run r = cli({"allan", f});
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.startsWith("error: " + f.toUtf8() + ": ") &&
                     r.err.contains("decompress it first"),
                 r.err.constData());
    }

    void topicOnANonBag() {
        const QString f = write_file(tmp.filePath("plain.csv"), recording_text(500, 8));
        const Run r = cli({"allan", f, "--topic", "/imu"});
        QCOMPARE(r.status, 2);
        QVERIFY2(r.err.contains("--topic") && r.err.contains("not a ROS 2 bag"), r.err.constData());
        QVERIFY(r.out.isEmpty());
    }

    // Topic names from the file reach the message escaped and cut: a NUL would end it, an
    // escape sequence would garble the terminal, 100 KB would drown it.
    void topicNamesEscaped() {
        static constexpr char kName[] = "/imu\0tail\x1b[2J";   // 13 bytes with the NUL inside
        const std::string hostile = std::string(kName, sizeof kName - 1) + std::string(100000, 'x');
        bagfx::write_file(path("hostile.mcap"), mcap_of(bagfx::imu_series(50, 100), {hostile}));
        const Run r = cli({"allan", tmp.filePath("hostile.mcap"), "--topic", "/missing"});
        QCOMPARE(r.status, 1);
        QVERIFY2(r.err.contains("\\x00tail\\x1b[2J"), r.err.left(300).constData());
        QVERIFY(!r.err.contains('\x1b') && !r.err.contains('\0'));
        QVERIFY2(r.err.size() < 1000, r.err.left(300).constData());
    }

    // Streaming encoders (no content size) and several frames read as the one-shot encoder's chunk.
    void zstdEncoders() {
        const auto v = bagfx::imu_series(3000, 200);
        bagfx::write_file(path("plain.mcap"), mcap_of(v, {"/imu"}));
        bagfx::write_file(path("streaming.mcap"), mcap_encoded(v, zstd_streaming));
        bagfx::write_file(path("frames.mcap"), mcap_encoded(v, zstd_frames));
        const Run plain = cli({"noise", tmp.filePath("plain.mcap"), "--format", "csv"});
        QVERIFY2(plain.status == 0, plain.err.constData());
        for (const QString f : {"streaming.mcap", "frames.mcap"}) {
            const Run r = cli({"noise", tmp.filePath(f), "--format", "csv"});
            QVERIFY2(r.status == 0, r.err.constData());
            QCOMPARE(r.out, plain.out);
        }
    }

    // A chunk without a content size whose record declares 4 GiB: refused after decompressing
    // what is there, without allocating the declared size.
    void zstdDeclaredTooLarge() {
        const auto v = bagfx::imu_series(500, 200);
        bagfx::write_file(path("declared.mcap"),
                          mcap_encoded(v, zstd_streaming, std::uint64_t(4) << 30));
        Fault small;
        small.timeout_ms = 20000;
        const Run r =
            cli_with_memory_limit(qint64(1) << 30, {"allan", tmp.filePath("declared.mcap")}, small);
        QVERIFY(r.finished);
        QCOMPARE(r.status, 1);
        QVERIFY2(
            r.err.contains("expected the declared 4294967296") && r.err.contains("declared.mcap"),
            r.err.constData());
        QVERIFY2(r.ms < 5000, qPrintable(QString::number(r.ms)));
    }
};

QTEST_GUILESS_MAIN(FaultBags)
#include "tst_fault_bags.moc"
