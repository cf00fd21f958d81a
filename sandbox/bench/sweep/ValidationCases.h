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

// What varies across a validation case's runs: the solver, and the spacings and time-step
// factors it runs at (one run each, spacing outer).
struct RunGroup {
    std::string solver;
    std::vector<double> spacings, factors;
};
// Copies of base with each group's solver, spacing and factor set, in the order given.
std::vector<CaseSpec> expandRuns(const CaseSpec& base, const std::vector<RunGroup>& groups);
// length / n for each n: the spacing with n of them over a length [m].
std::vector<double> spacingsOver(double length, const std::vector<double>& counts);
// True when --solvers is empty or names the solver.
bool solverWanted(const SweepOptions& o, const std::string& solver);
// The path of a scene file of scenes/validation/ under o.sceneDir.
std::string validationScene(const SweepOptions& o, const std::string& file);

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
