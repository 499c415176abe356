// rosbag2 sqlite3 storage: tables topics(id, name, type, serialization_format, ...) and
// messages(id, topic_id, timestamp, data). Messages are read in timestamp order, as
// `ros2 bag play` does.
#include <map>
#include <memory>

#include <sqlite3.h>

#include "bag_internal.hpp"
#include "gyroprint/common/error.hpp"

namespace gp::rosbag {
namespace {

struct DbClose {
    void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StmtFinalize {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Db = std::unique_ptr<sqlite3, DbClose>;
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalize>;

std::string text_column(sqlite3_stmt* s, int i) {
    const unsigned char* t = sqlite3_column_text(s, i);
    return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
}

Stmt prepare(sqlite3* db, const std::string& path, const char* sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) {
        std::string msg = sqlite3_errmsg(db);
        sqlite3_finalize(s);
        throw InputError(path, "not a rosbag2 SQLite bag (" + msg + ")");
    }
    return Stmt(s);
}

void step_error(sqlite3* db, const std::string& path) {
    throw InputError(path, std::string("cannot read the SQLite bag: ") + sqlite3_errmsg(db));
}

}   // namespace

void scan_db3(const std::string& path, BagSink& sink) {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
    Db db(raw);
    if (rc != SQLITE_OK)
        throw InputError(path, std::string("cannot open the SQLite bag: ") +
                                   (raw ? sqlite3_errmsg(raw) : "out of memory"));
    sqlite3_busy_timeout(db.get(), 2000);

    std::map<std::int64_t, std::string> names;
    {
        auto s = prepare(db.get(), path,
                         "SELECT id, name, type, serialization_format FROM topics ORDER BY id");
        int r;
        while ((r = sqlite3_step(s.get())) == SQLITE_ROW) {
            const std::int64_t id = sqlite3_column_int64(s.get(), 0);
            std::string name = text_column(s.get(), 1);
            sink.topic(name, text_column(s.get(), 2), text_column(s.get(), 3));
            names[id] = std::move(name);
        }
        if (r != SQLITE_DONE) step_error(db.get(), path);
    }
    {
        auto s =
            prepare(db.get(), path, "SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id");
        int r;
        while ((r = sqlite3_step(s.get())) == SQLITE_ROW) {
            auto it = names.find(sqlite3_column_int64(s.get(), 0));
            if (it != names.end())
                sink.count(it->second, static_cast<std::size_t>(sqlite3_column_int64(s.get(), 1)));
        }
        if (r != SQLITE_DONE) step_error(db.get(), path);
    }
    for (const auto& [id, name] : names) {
        if (!sink.wants(name)) continue;
        auto s = prepare(
            db.get(), path,
            "SELECT id, timestamp, data FROM messages WHERE topic_id = ? ORDER BY timestamp, id");
        sqlite3_bind_int64(s.get(), 1, id);
        int r;
        while ((r = sqlite3_step(s.get())) == SQLITE_ROW) {
            MsgLoc loc;
            loc.kind = MsgLoc::Row;
            loc.a = static_cast<std::uint64_t>(sqlite3_column_int64(s.get(), 0));
            const std::int64_t t = sqlite3_column_int64(s.get(), 1);
            const void* blob = sqlite3_column_blob(s.get(), 2);
            const int n = sqlite3_column_bytes(s.get(), 2);
            sink.message(name, t, static_cast<const std::uint8_t*>(blob),
                         n > 0 ? static_cast<std::size_t>(n) : 0, loc);
        }
        if (r != SQLITE_DONE) step_error(db.get(), path);
    }
}

}   // namespace gp::rosbag
