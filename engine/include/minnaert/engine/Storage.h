#pragma once
// Component storage, data-oriented: a Table is a set of rows addressed by
// stable generational ids (Entity) and a set of dense columns (structure of
// arrays), one per component, each a contiguous array of a trivially copyable
// type. Modules register their own tables and columns; a World owns the tables
// of one engine (no globals: two Worlds live side by side).
//
// Every row operation keeps all columns aligned: add (appends a zeroed row to
// every column), swap-remove (the last row moves into the hole) and permute
// (reorders every column by one permutation; used for spatial sorting).
// Entities stay valid across swap-remove and permute; row indices do not.
//
// Column access is by typed handle (Column<T>, resolved once by name), so the
// hot loops index a plain pointer. Thread safety: structural changes (add,
// remove, permute, addColumn) only between systems or by a system that writes
// the table; column data may be written by parallel systems that declared the
// column in their writes. Both are checked against the running system's
// declarations when access checking is on (Access.h).
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <unordered_map>
#include <vector>

#include "minnaert/engine/Access.h"

namespace mn {

struct Entity {
    std::uint32_t index = ~0u;     // slot in the table's sparse array
    std::uint32_t generation = 0;  // bumped each time the slot is freed
    bool valid() const { return index != ~0u; }
    friend bool operator==(Entity a, Entity b) = default;
};

class StorageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Table;

// Typed handle to a column of one table.
template <class T>
struct Column {
    Table* table = nullptr;
    std::uint32_t slot = ~0u;
    T* data() const;
    std::size_t size() const;
    std::span<T> span() const { return {data(), size()}; }
    T& operator[](std::size_t row) const { return data()[row]; }
};

class Table {
public:
    explicit Table(std::string name) : name_(std::move(name)) {}
    const std::string& name() const { return name_; }

    // Registers a column; registering the same name and type again returns it.
    template <class T>
    Column<T> addColumn(const std::string& name) {
        static_assert(std::is_trivially_copyable_v<T>, "columns hold trivially copyable types");
        if (auto it = byName_.find(name); it != byName_.end()) {
            if (*columns_[it->second]->type != typeid(T))
                throw StorageError("table '" + name_ + "': column '" + name +
                                   "' already registered with another type");
            return Column<T>{this, it->second};
        }
        if (access::checking()) access::checkStructure(name_, "new column");
        auto c = std::make_unique<ColumnData>();
        c->name = name;
        c->resource = name_ + "." + name;
        c->type = &typeid(T);
        c->elemSize = sizeof(T);
        c->bytes.resize(rows_ * sizeof(T), std::byte{0});
        columns_.push_back(std::move(c));
        byName_[name] = static_cast<std::uint32_t>(columns_.size() - 1);
        return Column<T>{this, static_cast<std::uint32_t>(columns_.size() - 1)};
    }
    template <class T>
    Column<T> column(const std::string& name) {
        auto it = byName_.find(name);
        if (it == byName_.end())
            throw StorageError("table '" + name_ + "' has no column '" + name + "'");
        if (*columns_[it->second]->type != typeid(T))
            throw StorageError("table '" + name_ + "': column '" + name + "' has another type");
        return Column<T>{this, it->second};
    }
    bool hasColumn(const std::string& name) const { return byName_.count(name) != 0; }
    std::vector<std::string> columnNames() const;

    std::size_t size() const { return rows_; }
    // Appends n zeroed rows; returns the row index of the first.
    std::size_t add(std::size_t n = 1, std::vector<Entity>* created = nullptr);
    // Swap-remove: the last row takes the removed row's place.
    void remove(Entity e);
    void removeRow(std::size_t row);
    void clear();
    void reserve(std::size_t rows);
    // Reorders every column: new row i takes old row newToOld[i]. Must be a
    // permutation of [0, size()); throws otherwise.
    void permute(std::span<const std::uint32_t> newToOld);
    // Changes whenever rows are added, removed or reordered (never for column writes): a
    // structure that maps rows (a neighbour grid's indices) is valid while it is unchanged.
    std::uint64_t rowsVersion() const { return rowsVersion_; }

    bool alive(Entity e) const;
    std::size_t rowOf(Entity e) const;  // throws for a dead entity
    Entity entityAt(std::size_t row) const { return rowToEntity_[row]; }

    // Untyped access (for writers such as snapshots).
    void* columnData(std::uint32_t slot) {
        if (access::checking()) checkAccess(slot);
        return columns_[slot]->bytes.data();
    }
    // The job-graph resource of a column: "<table>.<column>".
    const std::string& columnResource(std::uint32_t slot) const { return columns_[slot]->resource; }
    // Throws AccessError unless the running system may touch the column (Access.h).
    void checkAccess(std::uint32_t slot) const { access::checkColumn(name_, columns_[slot]->resource); }
    std::size_t columnElemSize(std::uint32_t slot) const { return columns_[slot]->elemSize; }

private:
    struct ColumnData {
        std::string name;
        std::string resource;  // "<table>.<column>"
        const std::type_info* type = nullptr;
        std::size_t elemSize = 0;
        std::vector<std::byte> bytes;
    };
    std::string name_;
    std::vector<std::unique_ptr<ColumnData>> columns_;
    std::unordered_map<std::string, std::uint32_t> byName_;
    std::size_t rows_ = 0;
    std::uint64_t rowsVersion_ = 0;
    std::vector<Entity> rowToEntity_;          // row -> entity
    std::vector<std::uint32_t> slotToRow_;     // entity.index -> row (~0u when free)
    std::vector<std::uint32_t> generations_;   // entity.index -> generation
    std::vector<std::uint32_t> freeSlots_;
    std::vector<std::byte> scratch_;

    template <class T>
    friend struct Column;
};

template <class T>
T* Column<T>::data() const {
    if (access::checking()) [[unlikely]]
        table->checkAccess(slot);
    return reinterpret_cast<T*>(table->columns_[slot]->bytes.data());
}
template <class T>
std::size_t Column<T>::size() const {
    return table->rows_;
}

class World {
public:
    Table& addTable(const std::string& name);  // or the existing one
    Table& table(const std::string& name);     // throws when absent
    bool hasTable(const std::string& name) const { return tables_.count(name) != 0; }

    // Named non-column resources (a grid, a mesh): any object a module owns,
    // stored type-erased so systems find it by name.
    template <class T>
    T& addResource(const std::string& name, std::unique_ptr<T> obj) {
        T& ref = *obj;
        resources_[name] = std::shared_ptr<void>(std::move(obj));
        return ref;
    }
    template <class T>
    T& resource(const std::string& name) {
        auto it = resources_.find(name);
        if (it == resources_.end()) throw StorageError("world has no resource '" + name + "'");
        return *static_cast<T*>(it->second.get());
    }
    bool hasResource(const std::string& name) const { return resources_.count(name) != 0; }

private:
    std::unordered_map<std::string, std::unique_ptr<Table>> tables_;
    std::unordered_map<std::string, std::shared_ptr<void>> resources_;
};

}  // namespace mn
