#pragma once
// The validation cases that live in their own source files (ValidationSection.cpp runs them,
// marks the Pareto front and the convergence order over every case's metrics).
#include <string>
#include <utility>
#include <vector>

#include "CaseRunner.h"
#include "Csv.h"
#include "Sections.h"

namespace mn::bench {

// One run's error on one metric against its reference.
struct ValidationMetric {
    std::string caseName, metric, reference;
    CaseResult run;
    double error;
};

// The runs of the validation cases that sweep solver x spacing x time-step factor, as
// runValidation runs them (before the --solvers filter): ValidationSection.cpp,
// LaplaceValidation.cpp, DropValidation.cpp, RiseValidation.cpp.
std::vector<CaseSpec> hydrostaticRuns(const SweepOptions& o);
std::vector<CaseSpec> damBreakRuns(const SweepOptions& o);
std::vector<CaseSpec> laplaceRuns(const SweepOptions& o);
std::vector<CaseSpec> dropRuns(const SweepOptions& o);
std::vector<CaseSpec> riseRuns(const SweepOptions& o);
// Those cases by name (hydrostatic, dambreak, laplace, drop, rise), the ones --scenes
// picks (all when empty), each with its runs: what `bench_sweep --only validation --list`
// prints.
std::vector<std::pair<std::string, std::vector<CaseSpec>>> validationRunLists(const SweepOptions& o);

// LaplaceValidation.cpp: a resting bubble's pressure jump against 2 sigma / R. Appends its
// metrics; fills `table` (one row per run: radius, jump, Laplace's value, shape, currents).
void runLaplaceValidation(const SweepOptions& o, std::vector<ValidationMetric>& metrics, CsvTable& table);
CsvTable laplaceTable();

// DropValidation.cpp: an oscillating drop's period against Rayleigh's and its decay
// against Lamb's. Appends its metrics; fills `table` (one row per run: the fit) and
// `series` (the elongation against time).
void runDropValidation(const SweepOptions& o, std::vector<ValidationMetric>& metrics, CsvTable& table,
                       CsvTable& series);
CsvTable dropTable();
CsvTable dropSeriesTable();

}  // namespace mn::bench
