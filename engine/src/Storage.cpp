#include "minnaert/engine/Storage.h"

#include <algorithm>

namespace mn {

std::vector<std::string> Table::columnNames() const {
    std::vector<std::string> names;
    for (const auto& c : columns_) names.push_back(c->name);
    return names;
}

std::size_t Table::add(std::size_t n, std::vector<Entity>* created) {
    if (access::checking()) access::checkStructure(name_, "add rows");
    const std::size_t first = rows_;
    if (n > 0) ++rowsVersion_;
    for (auto& c : columns_) c->bytes.resize((rows_ + n) * c->elemSize, std::byte{0});
    for (std::size_t k = 0; k < n; ++k) {
        std::uint32_t slot;
        if (!freeSlots_.empty()) {
            slot = freeSlots_.back();
            freeSlots_.pop_back();
        } else {
            slot = static_cast<std::uint32_t>(slotToRow_.size());
            slotToRow_.push_back(~0u);
            generations_.push_back(0);
        }
        slotToRow_[slot] = static_cast<std::uint32_t>(rows_ + k);
        const Entity e{slot, generations_[slot]};
        rowToEntity_.push_back(e);
        if (created) created->push_back(e);
    }
    rows_ += n;
    return first;
}

bool Table::alive(Entity e) const {
    return e.index < slotToRow_.size() && slotToRow_[e.index] != ~0u &&
           generations_[e.index] == e.generation;
}

std::size_t Table::rowOf(Entity e) const {
    if (!alive(e))
        throw StorageError("table '" + name_ + "': entity " + std::to_string(e.index) + "/" +
                           std::to_string(e.generation) + " is not alive");
    return slotToRow_[e.index];
}

void Table::remove(Entity e) { removeRow(rowOf(e)); }

void Table::removeRow(std::size_t row) {
    if (access::checking()) access::checkStructure(name_, "remove a row");
    if (row >= rows_)
        throw StorageError("table '" + name_ + "': row " + std::to_string(row) + " out of range");
    const std::size_t last = rows_ - 1;
    ++rowsVersion_;
    for (auto& c : columns_) {
        if (row != last)
            std::memcpy(c->bytes.data() + row * c->elemSize, c->bytes.data() + last * c->elemSize,
                        c->elemSize);
        c->bytes.resize(last * c->elemSize);
    }
    const Entity gone = rowToEntity_[row];
    slotToRow_[gone.index] = ~0u;
    ++generations_[gone.index];
    freeSlots_.push_back(gone.index);
    if (row != last) {
        rowToEntity_[row] = rowToEntity_[last];
        slotToRow_[rowToEntity_[row].index] = static_cast<std::uint32_t>(row);
    }
    rowToEntity_.pop_back();
    rows_ = last;
}

void Table::clear() {
    while (rows_ > 0) removeRow(rows_ - 1);
}

void Table::reserve(std::size_t rows) {
    if (access::checking()) access::checkStructure(name_, "reserve");
    for (auto& c : columns_) c->bytes.reserve(rows * c->elemSize);
    rowToEntity_.reserve(rows);
}

void Table::permute(std::span<const std::uint32_t> newToOld) {
    if (access::checking()) access::checkStructure(name_, "permute");
    if (newToOld.size() != rows_)
        throw StorageError("table '" + name_ + "': permutation of " + std::to_string(newToOld.size()) +
                           " rows for a table of " + std::to_string(rows_));
    // Validate: each old row exactly once.
    std::vector<std::uint8_t> seen(rows_, 0);
    for (std::uint32_t o : newToOld) {
        if (o >= rows_ || seen[o])
            throw StorageError("table '" + name_ + "': not a permutation (row " + std::to_string(o) + ")");
        seen[o] = 1;
    }
    for (auto& c : columns_) {
        const std::size_t es = c->elemSize;
        scratch_.resize(rows_ * es);
        const std::byte* src = c->bytes.data();
        std::byte* dst = scratch_.data();
        for (std::size_t i = 0; i < rows_; ++i) std::memcpy(dst + i * es, src + newToOld[i] * es, es);
        c->bytes.swap(scratch_);
    }
    std::vector<Entity> ents(rows_);
    for (std::size_t i = 0; i < rows_; ++i) {
        ents[i] = rowToEntity_[newToOld[i]];
        slotToRow_[ents[i].index] = static_cast<std::uint32_t>(i);
    }
    rowToEntity_.swap(ents);
    ++rowsVersion_;
}

Table& World::addTable(const std::string& name) {
    auto& t = tables_[name];
    if (!t) t = std::make_unique<Table>(name);
    return *t;
}

Table& World::table(const std::string& name) {
    auto it = tables_.find(name);
    if (it == tables_.end()) throw StorageError("world has no table '" + name + "'");
    return *it->second;
}

}  // namespace mn
