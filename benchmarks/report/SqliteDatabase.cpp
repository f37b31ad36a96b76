#include "SqliteDatabase.h"

#include "common/CommandLineSupport.h"

#include <sqlite3.h>

namespace ompl_dirt::report
{
    using cli::UsageError;

    void SqliteDatabase::Statement::Finalize::operator()(sqlite3_stmt *statement) const
    {
        sqlite3_finalize(statement);
    }

    void SqliteDatabase::Close::operator()(sqlite3 *db) const
    {
        sqlite3_close(db);
    }

    SqliteDatabase::Statement::Statement(sqlite3_stmt *statement) : statement_(statement) {}

    bool SqliteDatabase::Statement::step()
    {
        const int rc = sqlite3_step(statement_.get());
        if (rc == SQLITE_ROW)
            return true;
        if (rc == SQLITE_DONE)
            return false;
        throw UsageError(std::string("reading the database failed: ") +
                         sqlite3_errmsg(sqlite3_db_handle(statement_.get())));
    }

    int SqliteDatabase::Statement::columns() const
    {
        return sqlite3_column_count(statement_.get());
    }

    std::string SqliteDatabase::Statement::name(int i) const
    {
        const char *n = sqlite3_column_name(statement_.get(), i);
        return n ? n : "";
    }

    std::optional<int> SqliteDatabase::Statement::column(const std::string &name) const
    {
        for (int i = 0; i < columns(); ++i)
            if (this->name(i) == name)
                return i;
        return std::nullopt;
    }

    std::optional<double> SqliteDatabase::Statement::number(std::optional<int> i) const
    {
        if (!i || sqlite3_column_type(statement_.get(), *i) == SQLITE_NULL)
            return std::nullopt;
        return sqlite3_column_double(statement_.get(), *i);
    }

    std::string SqliteDatabase::Statement::text(int i) const
    {
        const unsigned char *t = sqlite3_column_text(statement_.get(), i);
        return t ? reinterpret_cast<const char *>(t) : "";
    }

    SqliteDatabase::SqliteDatabase(const std::string &path) : path_(path)
    {
        sqlite3 *handle = nullptr;
        const int rc = sqlite3_open_v2(path.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr);
        db_.reset(handle);
        if (rc != SQLITE_OK)
            throw UsageError("cannot open '" + path + "': " + (handle ? sqlite3_errmsg(handle) : "out of memory"));
    }

    SqliteDatabase::Statement SqliteDatabase::query(const std::string &sql) const
    {
        sqlite3_stmt *statement = nullptr;
        if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &statement, nullptr) != SQLITE_OK)
        {
            const std::string message = sqlite3_errmsg(db_.get());
            sqlite3_finalize(statement);
            throw UsageError("'" + path_ + "' is not an ompl_benchmark_statistics database (" + message + ")");
        }
        return Statement(statement);
    }

    std::set<std::string> SqliteDatabase::tables() const
    {
        std::set<std::string> names;
        Statement s = query("SELECT name FROM sqlite_master WHERE type = 'table'");
        while (s.step())
            names.insert(s.text(0));
        return names;
    }

    std::set<std::string> SqliteDatabase::columns(const std::string &table) const
    {
        std::set<std::string> names;
        Statement s = query("PRAGMA table_info(" + table + ")");
        while (s.step())
            names.insert(s.text(1));
        return names;
    }
}  // namespace ompl_dirt::report
