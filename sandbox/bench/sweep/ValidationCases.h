#pragma once
// The validation cases that live in their own source files (ValidationSection.cpp runs them,
// marks the Pareto front and the convergence order over every case's metrics).
#include <string>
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
