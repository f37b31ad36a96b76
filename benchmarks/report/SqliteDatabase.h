#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace ompl_dirt::report
{
    /// A read-only connection to an SQLite database, whose results are read by column name. Errors are
    /// cli::UsageError naming the database: a database that is not what the report expects is the user's to fix.
    /// Owns the handle; movable, not copyable.
    class SqliteDatabase
    {
    public:
        /// One query; its rows are read one at a time with step(). Owns the statement; movable, not copyable.
        class Statement
        {
        public:
            /// The next row; false after the last.
            bool step();
            /// The number of result columns, and the name of column `i` (0 <= i < columns()).
            int columns() const;
            std::string name(int i) const;
            /// The index of the result column called `name`; nullopt when the query has none.
            std::optional<int> column(const std::string &name) const;
            /// The value of the current row's column `i` as a number; nullopt for NULL (OMPL's "inf" and missing
            /// values) and for a column the query lacks (`i` nullopt).
            std::optional<double> number(std::optional<int> i) const;
            /// The value as text; "" for NULL.
            std::string text(int i) const;

        private:
            friend class SqliteDatabase;
            struct Finalize
            {
                void operator()(sqlite3_stmt *statement) const;
            };
            explicit Statement(sqlite3_stmt *statement);
            std::unique_ptr<sqlite3_stmt, Finalize> statement_;
        };

        /// Opens `path` read-only. Throws cli::UsageError "cannot open '<path>': <why>".
        explicit SqliteDatabase(const std::string &path);

        const std::string &path() const
        {
            return path_;
        }
        /// Prepares `sql`. Throws cli::UsageError "'<path>' is not an ompl_benchmark_statistics database
        /// (<SQLite's message>)" when SQLite rejects it (e.g. no such table).
        Statement query(const std::string &sql) const;
        /// The names of the tables.
        std::set<std::string> tables() const;
        /// The names of the columns of `table`.
        std::set<std::string> columns(const std::string &table) const;

    private:
        struct Close
        {
            void operator()(sqlite3 *db) const;
        };
        std::string path_;
        std::unique_ptr<sqlite3, Close> db_;
    };
}  // namespace ompl_dirt::report
