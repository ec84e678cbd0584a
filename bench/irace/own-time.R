# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# irace's own CPU time per experiment run, on this machine: irace 3.5 with an in-process R target of the
# peer formula (docs/iterated-frace.md, "The peer scenario"; the same formula dtf_bench_tuning gives dtf),
# so no process is started. The target's own time is measured apart, by calling it again on every
# experiment irace ran (from its log), and subtracted; what remains is divided by the experiments irace
# ran, not by the budget. Prints one line per seed and then "MEDIAN <us per experiment>".
#
#   Rscript bench/irace/own-time.R PARAMETERS INSTANCES BUDGET RUNS
suppressMessages(library(irace))
args <- commandArgs(trailingOnly = TRUE)
parameterFile <- normalizePath(args[1])
instancesFile <- normalizePath(args[2])
budget <- as.integer(args[3])
runs <- as.integer(args[4])

num <- function(v) {
  v <- suppressWarnings(as.numeric(v))
  if (length(v) == 0 || is.na(v)) 0 else v
}
peer <- function(x, instance, seed) {
  k <- as.numeric(sub("inst", "", instance))
  set.seed(seed)
  c <- (num(x[["att"]]) - 3.2)^2 + 2 * (num(x[["alpha"]]) - 0.3 - 0.02 * k)^2 + 0.5 * abs(num(x[["nstates"]]) - 3)
  c <- c + switch(as.character(x[["mode"]]), low = 0.4, high = 0.2, 0)
  a <- as.character(x[["algo"]])
  c <- c + if (a == "exploration") 0.1 + ((num(x[["rwm"]]) - 42) / 50)^2 else if (a == "attraction") 0.6 else 0.9
  c + 0.05 * k + 0.15 * rnorm(1)
}
target <- function(experiment, scenario) {
  list(cost = peer(experiment$configuration, experiment$instance, experiment$seed))
}
cpu <- function() {
  t <- proc.time()
  t[["user.self"]] + t[["sys.self"]]
}

work <- tempfile("irace-own-time-")
dir.create(work)
perExperiment <- numeric(0)
for (seed in seq_len(runs)) {
  s <- defaultScenario()
  s$parameterFile <- parameterFile
  s$trainInstancesDir <- ""  # else irace prefixes its default folder, ./Instances
  s$trainInstancesFile <- instancesFile
  s$targetRunner <- target
  s$maxExperiments <- budget
  s$seed <- seed
  s$digits <- 4
  s$execDir <- work
  s$logFile <- file.path(work, "irace.Rdata")
  s$quiet <- TRUE
  s <- checkScenario(s)
  p <- readParameters(s$parameterFile)
  t0 <- cpu()
  invisible(capture.output(irace(scenario = s, parameters = p)))
  total <- cpu() - t0
  # The target's own share: every experiment of the log run once more, timed alone.
  load(s$logFile)
  log <- iraceResults$experimentLog
  configurations <- iraceResults$allConfigurations
  instances <- iraceResults$scenario$instances
  seeds <- iraceResults$state$.irace$instancesList
  calls <- lapply(seq_len(nrow(log)), function(i) {
    row <- log[i, ]
    list(x = as.list(configurations[configurations$.ID. == row[["configuration"]], , drop = FALSE]),
         instance = instances[seeds[row[["instance"]], "instance"]],
         seed = seeds[row[["instance"]], "seed"])
  })
  t1 <- cpu()
  for (e in calls) peer(e$x, e$instance, e$seed)
  targetTime <- cpu() - t1
  n <- nrow(log)
  us <- 1e6 * (total - targetTime) / n
  cat(sprintf("seed %d: %d experiments run, %.3f s in all, %.3f s of it the target -> %.1f us per experiment\n",
              seed, n, total, targetTime, us))
  perExperiment <- c(perExperiment, us)
}
cat(sprintf("MEDIAN %.1f\n", median(perExperiment)))
