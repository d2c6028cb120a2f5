// SPDX-License-Identifier: AGPL-3.0-or-later
// The CDS store on SQLite (schema in io/cds_store.h). The only file that includes sqlite3.h.
#include <charconv>

#include <fmt/format.h>
#include <sqlite3.h>

#include <array>
#include <limits>
#include <map>
#include <set>

#include "io/atomic_write.h"
#include "io/cds_codec.h"
#include "io/cds_store.h"
#include "kernel/error.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using vt::EntityId;

constexpr std::int64_t kApplicationId = 0x56544D43;  // "VTMC"
constexpr std::string_view kApplicationName = "vtmesh-cds";
constexpr const char* kFileHashKey = "hash ";  // meta key of a RunFile: "hash mesh.bdf"

constexpr const char* kSchema[] = {
    "CREATE TABLE meta(key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL)",
    "CREATE TABLE parameter(name TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL)",
    "CREATE TABLE reasoner(position INTEGER PRIMARY KEY, name TEXT NOT NULL)",
    "CREATE TABLE entity(id INTEGER PRIMARY KEY, type TEXT NOT NULL, name TEXT NOT NULL,"
    " kind TEXT NOT NULL, origin TEXT NOT NULL, point_x REAL, point_y REAL, point_z REAL,"
    " start_vertex INTEGER, end_vertex INTEGER, mid_x REAL, mid_y REAL, mid_z REAL,"
    " length REAL, polyline BLOB, area REAL, centroid_x REAL, centroid_y REAL,"
    " centroid_z REAL, surface_kind TEXT, surface_params BLOB, provenance TEXT,"
    " patch_points BLOB, patch_triangles BLOB, design_index INTEGER, analysis_index INTEGER)",
    "CREATE TABLE design_topology(bounded INTEGER NOT NULL, position INTEGER NOT NULL,"
    " bounding INTEGER NOT NULL, orientation INTEGER NOT NULL, role TEXT NOT NULL,"
    " PRIMARY KEY(bounded, position))",
    "CREATE TABLE analysis_topology(bounded INTEGER NOT NULL, position INTEGER NOT NULL,"
    " bounding INTEGER NOT NULL, orientation INTEGER NOT NULL, role TEXT NOT NULL,"
    " PRIMARY KEY(bounded, position))",
    "CREATE TABLE vt_relation(operation INTEGER NOT NULL, kind TEXT NOT NULL,"
    " virtual_entity INTEGER NOT NULL, host INTEGER, orientation INTEGER NOT NULL)",
    // No declared type: the value keeps the SQLite type it was bound with.
    "CREATE TABLE recipe(entity INTEGER NOT NULL, key TEXT NOT NULL, value NOT NULL,"
    " PRIMARY KEY(entity, key))",
    "CREATE TABLE collector(cell INTEGER PRIMARY KEY, property_id INTEGER NOT NULL,"
    " first_element INTEGER NOT NULL, last_element INTEGER NOT NULL,"
    " element_count INTEGER NOT NULL, nodes BLOB NOT NULL)",
    "CREATE TABLE band(cell INTEGER NOT NULL, position INTEGER NOT NULL, from_height REAL NOT NULL,"
    " to_height REAL NOT NULL, layers INTEGER NOT NULL, PRIMARY KEY(cell, position))",
};
constexpr std::array<std::string_view, 10> kTables{
    "analysis_topology", "band",     "collector", "design_topology", "entity",
    "meta",              "parameter", "reasoner", "recipe",          "vt_relation"};

// Reading blames the file's content for what SQLite reports, unless the environment failed.
bool is_environment_failure(int rc) {
  switch (rc & 0xFF) {
    case SQLITE_IOERR: case SQLITE_CANTOPEN: case SQLITE_BUSY: case SQLITE_LOCKED:
    case SQLITE_NOMEM: case SQLITE_FULL: case SQLITE_PERM: case SQLITE_READONLY:
      return true;
    default:
      return false;
  }
}

class Database {
 public:
  Database(const fs::path& file, bool write)
      : file_(file), op_(write ? "write_cds" : "read_cds"), write_(write) {
    const int flags = write ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
    const int rc = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
      sqlite3_close_v2(db_);  // SQLite allocates a handle even when opening fails
      db_ = nullptr;
      fail(rc, "cannot open");
    }
    sqlite3_extended_result_codes(db_, 1);
  }
  ~Database() { sqlite3_close_v2(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* handle() const { return db_; }

  void exec(const std::string& sql) {
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) fail(rc, sql);
  }

  void close() {
    const int rc = sqlite3_close(db_);
    if (rc != SQLITE_OK) fail(rc, "cannot close");
    db_ = nullptr;
  }

  // The message names the operation, the file, what failed and SQLite's reason.
  [[noreturn]] void fail(int rc, const std::string& what) const {
    std::string reason = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    if ((rc & 0xFF) == SQLITE_NOTADB) reason = "not a SQLite database (" + reason + ")";
    if ((rc & 0xFF) == SQLITE_CORRUPT) reason = "a damaged SQLite database (" + reason + ")";
    invalid(what + ": " + reason, write_ || is_environment_failure(rc));
  }
  [[noreturn]] void invalid(const std::string& message, bool environment = false) const {
    const std::string m = op_ + ": '" + file_.string() + "': " + message;
    if (environment) throw IoError(m);
    throw InputError(m);
  }

 private:
  sqlite3* db_ = nullptr;
  fs::path file_;
  std::string op_;
  bool write_;
};

class Statement {
 public:
  // `table` names the table in messages about a column's value.
  Statement(Database& db, std::string sql, std::string table = {})
      : db_(db), sql_(std::move(sql)), table_(std::move(table)) {
    const int rc = sqlite3_prepare_v2(db.handle(), sql_.c_str(), -1, &stmt_, nullptr);
    if (rc != SQLITE_OK) db_.fail(rc, sql_);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int i, std::int64_t v) { check(sqlite3_bind_int64(stmt_, i, v)); }
  void bind(int i, double v) { check(sqlite3_bind_double(stmt_, i, v)); }
  void bind(int i, std::string_view text) {
    check(sqlite3_bind_text64(stmt_, i, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8));
  }
  void bind_blob(int i, std::string_view bytes) {
    // A null pointer would bind NULL, not an empty blob.
    check(sqlite3_bind_blob64(stmt_, i, bytes.empty() ? "" : bytes.data(), bytes.size(),
                              SQLITE_TRANSIENT));
  }
  void bind(int i, EntityId id) { bind(i, static_cast<std::int64_t>(id.value())); }
  void bind(int i, const kernel::Vec3& p) {  // binds i, i + 1, i + 2
    bind(i, p.x);
    bind(i + 1, p.y);
    bind(i + 2, p.z);
  }

  // Executes an INSERT and readies the statement for the next row (all parameters NULL).
  void run() {
    const int rc = sqlite3_step(stmt_);
    if (rc != SQLITE_DONE) db_.fail(rc, sql_);
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  // Steps a SELECT: true while there is a row.
  bool next() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) db_.fail(rc, sql_);
    return false;
  }

  bool is_null(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
  int type(int c) const { return sqlite3_column_type(stmt_, c); }
  std::int64_t integer(int c) const {
    expect(c, type(c) == SQLITE_INTEGER, "INTEGER");
    return sqlite3_column_int64(stmt_, c);
  }
  double real(int c) const {
    expect(c, type(c) == SQLITE_FLOAT || type(c) == SQLITE_INTEGER, "REAL");
    return sqlite3_column_double(stmt_, c);
  }
  std::string text(int c) const {
    expect(c, type(c) == SQLITE_TEXT, "TEXT");
    return column_bytes(c, sqlite3_column_text(stmt_, c));
  }
  std::string blob(int c) const {
    expect(c, type(c) == SQLITE_BLOB, "BLOB");
    return column_bytes(c, sqlite3_column_blob(stmt_, c));
  }
  std::uint32_t u32(int c) const {
    const std::int64_t v = integer(c);
    if (v < 0 || v > std::numeric_limits<std::uint32_t>::max()) bad(c, std::to_string(v));
    return static_cast<std::uint32_t>(v);
  }
  EntityId id(int c) const {
    const std::uint32_t v = u32(c);
    if (!EntityId(v).valid()) bad(c, std::to_string(v));
    return EntityId(v);
  }
  [[noreturn]] void bad(int c, const std::string& value) const {
    db_.invalid(where(c) + " holds the invalid value " + value);
  }

 private:
  void check(int rc) const {
    if (rc != SQLITE_OK) db_.fail(rc, "bind in `" + sql_ + "`");
  }
  void expect(int c, bool ok, const char* wanted) const {
    static constexpr const char* kTypeNames[] = {"?", "INTEGER", "REAL", "TEXT", "BLOB", "NULL"};
    if (!ok) db_.invalid(where(c) + " holds " + kTypeNames[type(c)] + ", expected " + wanted);
  }
  // "table entity, row id = 9: column 'length'"; only called just before throwing, since
  // reading column 0 as text may convert it.
  std::string where(int c) const {
    std::string w = table_.empty() ? "`" + sql_ + "`" : "table " + table_;
    if (c != 0 && type(0) != SQLITE_NULL)
      w += ", row " + std::string(sqlite3_column_name(stmt_, 0)) + " = " +
           reinterpret_cast<const char*>(sqlite3_column_text(stmt_, 0));
    return w + ": column '" + sqlite3_column_name(stmt_, c) + "'";
  }
  std::string column_bytes(int c, const void* data) const {
    const int n = sqlite3_column_bytes(stmt_, c);
    return n > 0 ? std::string(static_cast<const char*>(data), static_cast<std::size_t>(n))
                 : std::string();
  }

  Database& db_;
  std::string sql_;
  std::string table_;
  sqlite3_stmt* stmt_ = nullptr;
};

// ---------------------------------------------------------------- writing

void write_meta(Database& db, const vt::Cds& cds) {
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  db.exec("PRAGMA user_version = " + std::to_string(cds.schema_version));
  Statement s(db, "INSERT INTO meta(key, value) VALUES (?1, ?2)");
  const std::pair<std::string, std::string> rows[] = {
      {"application", std::string(kApplicationName)},
      {"last_id", std::to_string(cds.last_id)},
      {"size", fmt::format("{}", cds.size)},  // the shortest text that reads back exactly
      {"schema_version", std::to_string(cds.schema_version)},
      {"source_hash", cds.source_hash}};
  for (const auto& [key, value] : rows) {
    s.bind(1, key);
    s.bind(2, value);
    s.run();
  }
  for (const vt::RunFile& f : cds.files) {  // 'hash <file>' sorts after the keys above
    s.bind(1, std::string(kFileHashKey) + f.name);
    s.bind(2, f.hash);
    s.run();
  }
}

void write_run_info(Database& db, const vt::Cds& cds) {
  Statement p(db, "INSERT INTO parameter(name, value) VALUES (?1, ?2)");
  for (const vt::Parameter& x : cds.parameters) {
    p.bind(1, x.name);
    p.bind(2, x.value);
    p.run();
  }
  Statement r(db, "INSERT INTO reasoner(position, name) VALUES (?1, ?2)");
  for (std::size_t i = 0; i < cds.reasoners.size(); ++i) {
    r.bind(1, static_cast<std::int64_t>(i));
    r.bind(2, cds.reasoners[i]);
    r.run();
  }
}

// Binds the geometry columns of an entity row (6 .. 24); the others stay NULL.
void bind_geometry(Statement& s, const vt::Geometry& geometry) {
  if (const auto* v = std::get_if<vt::VertexGeometry>(&geometry)) s.bind(6, v->point);
  if (const auto* e = std::get_if<vt::EdgeGeometry>(&geometry)) {
    s.bind(9, e->start);
    s.bind(10, e->end);
    s.bind(11, e->midpoint);
    s.bind(14, e->length);
    s.bind_blob(15, detail::encode_points(e->polyline));
  }
  if (const auto* f = std::get_if<vt::FaceGeometry>(&geometry)) {
    s.bind(16, f->area);
    s.bind(17, f->centroid);
    s.bind(20, kernel::surface_kind(f->surface));
    s.bind_blob(21, detail::encode_surface_params(f->surface));
    s.bind(22, detail::encode_strings(f->provenance));
    s.bind_blob(23, detail::encode_points(f->patch.points));
    s.bind_blob(24, detail::encode_triangles(f->patch.triangles));
  }
}

void write_entities(Database& db, const std::vector<vt::Entity>& entities) {
  Statement s(db, "INSERT INTO entity VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12,"
                  " ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26)");
  for (const vt::Entity& e : entities) {
    s.bind(1, e.id);
    s.bind(2, to_string(e.type));
    s.bind(3, e.name);
    s.bind(4, to_string(e.kind));
    s.bind(5, to_string(e.origin));
    bind_geometry(s, e.geometry);
    if (e.design_index != vt::kNoIndex) s.bind(25, static_cast<std::int64_t>(e.design_index));
    if (e.analysis_index != vt::kNoIndex) s.bind(26, static_cast<std::int64_t>(e.analysis_index));
    s.run();
  }
}

void write_topology(Database& db, const std::string& table,
                    const std::vector<vt::TopologyRow>& rows) {
  Statement s(db, "INSERT INTO " + table + "(bounded, position, bounding, orientation, role)"
                                           " VALUES (?1, ?2, ?3, ?4, ?5)");
  for (const vt::TopologyRow& r : rows) {
    s.bind(1, r.bounded);
    s.bind(2, static_cast<std::int64_t>(r.position));
    s.bind(3, r.bounding);
    s.bind(4, static_cast<std::int64_t>(r.orientation));
    s.bind(5, to_string(r.role));
    s.run();
  }
}

void write_vt_relation(Database& db, const std::vector<vt::VtRow>& rows) {
  Statement s(db, "INSERT INTO vt_relation(operation, kind, virtual_entity, host, orientation)"
                  " VALUES (?1, ?2, ?3, ?4, ?5)");
  for (const vt::VtRow& r : rows) {
    s.bind(1, static_cast<std::int64_t>(r.operation));
    s.bind(2, to_string(r.kind));
    s.bind(3, r.virtual_entity);
    if (r.host.valid()) s.bind(4, r.host);  // else NULL: an orphan
    s.bind(5, static_cast<std::int64_t>(r.orientation));
    s.run();
  }
}

void write_recipe_and_collectors(Database& db, const vt::Cds& cds) {
  Statement r(db, "INSERT INTO recipe(entity, key, value) VALUES (?1, ?2, ?3)");
  for (const vt::RecipeRow& x : cds.recipe) {
    r.bind(1, x.entity);
    r.bind(2, x.key);
    std::visit([&](const auto& v) { r.bind(3, v); }, x.value);
    r.run();
  }
  Statement c(db, "INSERT INTO collector(cell, property_id, first_element, last_element,"
                  " element_count, nodes) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const vt::CollectorRow& x : cds.collectors) {
    c.bind(1, x.cell);
    c.bind(2, static_cast<std::int64_t>(x.property_id));
    c.bind(3, static_cast<std::int64_t>(x.first_element));
    c.bind(4, static_cast<std::int64_t>(x.last_element));
    c.bind(5, static_cast<std::int64_t>(x.element_count));
    c.bind_blob(6, detail::encode_ids(x.nodes));
    c.run();
  }
  Statement b(db, "INSERT INTO band(cell, position, from_height, to_height, layers) VALUES (?1, ?2, ?3, ?4, ?5)");
  for (const vt::BandRow& x : cds.bands) {
    b.bind(1, x.cell);
    b.bind(2, static_cast<std::int64_t>(x.position));
    b.bind(3, x.from);
    b.bind(4, x.to);
    b.bind(5, x.layers);
    b.run();
  }
}

void write_database(const fs::path& tmp, const vt::Cds& cds) {
  Database db(tmp, true);
  // A fixed page size keeps the bytes independent of the library's default; the rollback
  // journal stays in memory because a failed write discards the whole temporary file.
  db.exec("PRAGMA page_size = 4096");
  db.exec("PRAGMA journal_mode = MEMORY");
  db.exec("BEGIN");
  for (const char* sql : kSchema) db.exec(sql);
  write_meta(db, cds);
  write_run_info(db, cds);
  write_entities(db, cds.entities);
  write_topology(db, "design_topology", cds.design_topology);
  write_topology(db, "analysis_topology", cds.analysis_topology);
  write_vt_relation(db, cds.vt_relation);
  write_recipe_and_collectors(db, cds);
  db.exec("COMMIT");
  db.close();
}

}  // namespace

void write_cds(const fs::path& file, const vt::Cds& cds) {
  const std::vector<std::string> violations = vt::check_valid(cds);
  VTM_REQUIRE(violations.empty(), "write_cds: '" + file.string() + "': invalid CDS (" +
                                      std::to_string(violations.size()) +
                                      " violations), first: " +
                                      (violations.empty() ? "" : violations.front()));
  write_atomically(file, "write_cds", [&](const fs::path& tmp) { write_database(tmp, cds); },
                   {"-journal"});
}

namespace {

// ---------------------------------------------------------------- reading

using Columns = const Statement&;

kernel::Vec3 vec3(Columns s, int c) { return {s.real(c), s.real(c + 1), s.real(c + 2)}; }

template <class E>
E word(Columns s, int c, std::optional<E> (*parse)(std::string_view)) {
  const std::string w = s.text(c);
  const std::optional<E> e = parse(w);
  if (!e) s.bad(c, "'" + w + "'");
  return *e;
}

template <class T>
T decoded(Columns s, int c, std::optional<T> value) {
  if (!value) s.bad(c, "(cannot decode it)");
  return *std::move(value);
}

int orientation(Columns s, int c) {
  const std::int64_t v = s.integer(c);
  if (v != 1 && v != -1) s.bad(c, std::to_string(v));
  return static_cast<int>(v);
}

struct Identity {
  std::string source_hash;
  std::uint32_t last_id = 0;
  double size = 0;
  std::vector<vt::RunFile> files;
};

// Application id, schema version, tables and meta.
Identity read_identity(Database& db) {
  Statement app(db, "PRAGMA application_id");
  const std::int64_t id = app.next() ? app.integer(0) : 0;
  if (id != kApplicationId)
    db.invalid("a SQLite database but not a vtmesh CDS (application_id " + std::to_string(id) +
               ", expected " + std::to_string(kApplicationId) + ")");
  Statement user(db, "PRAGMA user_version");
  const std::int64_t version = user.next() ? user.integer(0) : 0;
  if (version > 0 && version < vt::kSchemaVersion)
    db.invalid("CDS schema version " + std::to_string(version) + " was written by an older vtmesh and has no"
               " persistent entity ids; this build reads version " + std::to_string(vt::kSchemaVersion) +
               ": mesh the model again with `vtmesh mesh`");
  if (version != vt::kSchemaVersion)
    db.invalid("CDS schema version " + std::to_string(version) +
               " is not known to this build, which reads version " +
               std::to_string(vt::kSchemaVersion));
  std::set<std::string> tables;
  Statement t(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
  while (t.next()) tables.insert(t.text(0));
  for (std::string_view name : kTables)
    if (!tables.count(std::string(name)))
      db.invalid("not a vtmesh CDS: table '" + std::string(name) + "' is missing");
  std::map<std::string, std::string> meta;
  Statement m(db, "SELECT key, value FROM meta ORDER BY key", "meta");
  while (m.next()) meta[m.text(0)] = m.text(1);
  if (meta["application"] != kApplicationName)
    db.invalid("not a vtmesh CDS: meta 'application' is '" + meta["application"] + "'");
  if (meta["schema_version"] != std::to_string(version))
    db.invalid("meta 'schema_version' is '" + meta["schema_version"] +
               "' but the header's user_version is " + std::to_string(version));
  if (!meta.count("source_hash")) db.invalid("meta 'source_hash' is missing");
  const std::string& last = meta["last_id"];
  const bool digits = !last.empty() && last.size() <= 10 && last.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoull(last) > 0xFFFFFFFEull) db.invalid("meta 'last_id' is '" + last + "', not an entity id");
  const std::string& size_text = meta["size"];
  double size = 0;
  const auto [end, ec] = std::from_chars(size_text.data(), size_text.data() + size_text.size(), size);
  if (size_text.empty() || ec != std::errc() || end != size_text.data() + size_text.size())
    db.invalid("meta 'size' is '" + size_text + "', not a number");
  std::vector<vt::RunFile> files;
  for (const auto& [key, value] : meta)
    if (key.rfind(kFileHashKey, 0) == 0) files.push_back({key.substr(std::string_view(kFileHashKey).size()), value});
  return {meta["source_hash"], static_cast<std::uint32_t>(std::stoull(last)), size, std::move(files)};
}

std::vector<vt::Parameter> read_parameters(Database& db) {
  Statement s(db, "SELECT name, value FROM parameter ORDER BY name", "parameter");
  std::vector<vt::Parameter> out;
  while (s.next()) out.push_back({s.text(0), s.text(1)});
  return out;
}

std::vector<std::string> read_reasoners(Database& db) {
  Statement s(db, "SELECT position, name FROM reasoner ORDER BY position", "reasoner");
  std::vector<std::string> out;
  while (s.next()) {
    if (s.integer(0) != static_cast<std::int64_t>(out.size()))
      s.bad(0, std::to_string(s.integer(0)));  // positions run 0, 1, 2, ...
    out.push_back(s.text(1));
  }
  return out;
}

vt::Geometry read_geometry(Columns s, vt::EntityType type) {
  using vt::EntityType;
  if (type == EntityType::Vertex) return vt::VertexGeometry{vec3(s, 5)};
  if (type == EntityType::Edge)
    return vt::EdgeGeometry{s.id(8), s.id(9), vec3(s, 10), s.real(13),
                            decoded(s, 14, detail::decode_points(s.blob(14)))};
  if (type != EntityType::Face) return {};
  vt::FaceGeometry f;
  f.area = s.real(15);
  f.centroid = vec3(s, 16);
  f.surface = decoded(s, 20, detail::decode_surface(s.text(19), s.blob(20)));
  f.provenance = decoded(s, 21, detail::decode_strings(s.text(21)));
  f.patch.points = decoded(s, 22, detail::decode_points(s.blob(22)));
  f.patch.triangles = decoded(s, 23, detail::decode_triangles(s.blob(23)));
  return f;
}

std::vector<vt::Entity> read_entities(Database& db) {
  Statement s(db, "SELECT id, type, name, kind, origin, point_x, point_y, point_z,"
                  " start_vertex, end_vertex, mid_x, mid_y, mid_z, length, polyline, area,"
                  " centroid_x, centroid_y, centroid_z, surface_kind, surface_params,"
                  " provenance, patch_points, patch_triangles, design_index, analysis_index"
                  " FROM entity ORDER BY id",
              "entity");
  std::vector<vt::Entity> out;
  while (s.next()) {
    vt::Entity e;
    e.id = s.id(0);
    e.type = word(s, 1, vt::entity_type_from_string);
    e.name = s.text(2);
    e.kind = word(s, 3, vt::kind_from_string);
    e.origin = word(s, 4, vt::origin_from_string);
    e.geometry = read_geometry(s, e.type);
    e.design_index = s.is_null(24) ? vt::kNoIndex : s.u32(24);
    e.analysis_index = s.is_null(25) ? vt::kNoIndex : s.u32(25);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<vt::TopologyRow> read_topology(Database& db, const std::string& table) {
  Statement s(db, "SELECT bounded, position, bounding, orientation, role FROM " + table +
                      " ORDER BY bounded, position",
              table);
  std::vector<vt::TopologyRow> out;
  while (s.next())
    out.push_back(
        {s.id(0), s.id(2), orientation(s, 3), word(s, 4, vt::role_from_string), s.u32(1)});
  return out;
}

std::vector<vt::VtRow> read_vt_relation(Database& db) {
  // Orphans (host NULL) last, as the invalid id sorts in canonical order.
  Statement s(db, "SELECT operation, kind, virtual_entity, host, orientation FROM vt_relation"
                  " ORDER BY operation, virtual_entity, host IS NULL, host",
              "vt_relation");
  std::vector<vt::VtRow> out;
  while (s.next())
    out.push_back({s.u32(0), word(s, 1, vt::vt_operation_from_string), s.id(2),
                   s.is_null(3) ? EntityId() : s.id(3), orientation(s, 4)});
  return out;
}

vt::RecipeValue recipe_value(Columns s, int c) {
  if (s.type(c) == SQLITE_INTEGER) return s.integer(c);
  if (s.type(c) == SQLITE_FLOAT) return s.real(c);
  return s.text(c);
}

std::vector<vt::RecipeRow> read_recipe(Database& db) {
  Statement s(db, "SELECT entity, key, value FROM recipe ORDER BY entity, key", "recipe");
  std::vector<vt::RecipeRow> out;
  while (s.next()) out.push_back({s.id(0), s.text(1), recipe_value(s, 2)});
  return out;
}

std::vector<vt::CollectorRow> read_collectors(Database& db) {
  Statement s(db, "SELECT cell, property_id, first_element, last_element, element_count, nodes"
                  " FROM collector ORDER BY cell",
              "collector");
  std::vector<vt::CollectorRow> out;
  while (s.next()) {
    auto nodes = detail::decode_ids(s.blob(5));
    if (!nodes) s.bad(5, "a blob of " + std::to_string(s.blob(5).size()) + " bytes");
    out.push_back({s.id(0), s.u32(1), s.u32(2), s.u32(3), s.u32(4), std::move(*nodes)});
  }
  return out;
}

std::vector<vt::BandRow> read_bands(Database& db) {
  Statement s(db, "SELECT cell, position, from_height, to_height, layers FROM band ORDER BY cell, position", "band");
  std::vector<vt::BandRow> out;
  while (s.next()) out.push_back({s.id(0), s.u32(1), s.real(2), s.real(3), s.integer(4)});
  return out;
}

}  // namespace

vt::Cds read_cds(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw InputError("read_cds: '" + file.string() + "': no such file");
  if (fs::is_directory(file, ec))
    throw InputError("read_cds: '" + file.string() + "': is a folder, not a CDS file");
  Database db(file, false);
  vt::Cds cds;
  const Identity identity = read_identity(db);
  cds.source_hash = identity.source_hash;
  cds.last_id = identity.last_id;
  cds.size = identity.size;
  cds.files = identity.files;
  cds.parameters = read_parameters(db);
  cds.reasoners = read_reasoners(db);
  cds.entities = read_entities(db);
  cds.design_topology = read_topology(db, "design_topology");
  cds.analysis_topology = read_topology(db, "analysis_topology");
  cds.vt_relation = read_vt_relation(db);
  cds.recipe = read_recipe(db);
  cds.collectors = read_collectors(db);
  cds.bands = read_bands(db);
  const std::vector<std::string> violations = vt::check_valid(cds);
  if (!violations.empty()) {
    std::string first;
    for (std::size_t i = 0; i < violations.size() && i < 3; ++i) first += "\n  " + violations[i];
    db.invalid("holds an invalid CDS (" + std::to_string(violations.size()) + " violations):" +
               first);
  }
  return cds;
}

}  // namespace vtm::io
