// Small RAII wrappers of the sqlite3 C API: a connection with its cached prepared statements, one
// use of a statement, a write transaction, and a pool that lends each connection to one thread at
// a time (a connection is never used by two threads at once).
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace indicial::service::sqlite {

// A failed sqlite3 call: SQLite's extended result code and message.
class Error : public std::runtime_error {
 public:
  Error(int code, const std::string& message);
  int code() const { return code_; }  // e.g. SQLITE_BUSY, SQLITE_CONSTRAINT_PRIMARYKEY

 private:
  int code_;
};

// One use of a prepared statement: bind parameters (1-based), step through rows, read columns
// (0-based). Reset when it goes out of scope, so that no read snapshot outlives the use.
class Query {
 public:
  explicit Query(sqlite3_stmt* statement) : statement_(statement) {}
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  ~Query();

  Query& bind_text(int index, std::string_view value);
  Query& bind_integer(int index, std::int64_t value);
  Query& bind_real(int index, double value);

  bool step();  // true with a row to read, false when the statement has finished
  void run();   // steps to the end, ignoring any rows

  std::string text(int column) const;
  std::optional<std::string> optional_text(int column) const;  // nullopt for SQL NULL
  std::int64_t integer(int column) const;
  double real(int column) const;
  std::optional<double> optional_real(int column) const;  // nullopt for SQL NULL

 private:
  sqlite3_stmt* statement_;
};

class Connection {
 public:
  // Opens the database file read-write, creating it if absent.
  explicit Connection(const std::string& path);
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  ~Connection();

  void execute(const std::string& sql);  // one or more statements without parameters
  Query query(const std::string& sql);   // prepared on first use, then reused
  int changes() const;                   // rows changed by the last INSERT/UPDATE/DELETE
  bool in_transaction() const;
  sqlite3* handle() { return db_; }

 private:
  sqlite3* db_ = nullptr;
  std::unordered_map<std::string, sqlite3_stmt*> statements_;
};

// BEGIN IMMEDIATE ... COMMIT: takes the write lock at the start (waiting up to the busy timeout),
// so a transaction that reads and then writes never fails halfway on a lock. Rolled back when
// destroyed without commit(), e.g. when an exception leaves the scope.
class WriteTransaction {
 public:
  explicit WriteTransaction(Connection& connection);
  WriteTransaction(const WriteTransaction&) = delete;
  WriteTransaction& operator=(const WriteTransaction&) = delete;
  ~WriteTransaction();

  void commit();

 private:
  Connection& connection_;
  bool open_ = true;
};

// Connections to one database file, each lent to one caller at a time and kept for reuse.
class ConnectionPool {
 public:
  using Configure = std::function<void(Connection&)>;  // applied once to every new connection

  class Lease {
   public:
    Lease(ConnectionPool& pool, std::unique_ptr<Connection> connection)
        : pool_(pool), connection_(std::move(connection)) {}
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    ~Lease() { pool_.release(std::move(connection_)); }

    Connection& operator*() const { return *connection_; }
    Connection* operator->() const { return connection_.get(); }

   private:
    ConnectionPool& pool_;
    std::unique_ptr<Connection> connection_;
  };

  ConnectionPool(std::string path, Configure configure);
  Lease acquire();

 private:
  void release(std::unique_ptr<Connection> connection);

  std::string path_;
  Configure configure_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Connection>> idle_;
};

}  // namespace indicial::service::sqlite
