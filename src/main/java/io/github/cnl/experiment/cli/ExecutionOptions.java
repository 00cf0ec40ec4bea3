package io.github.cnl.experiment.cli;

import picocli.CommandLine.Option;

/** Options on how experiences run: the thread count and the progress bar. */
final class ExecutionOptions {

    @Option(names = "--threads", paramLabel = "N",
            description = "Experiences run at once (default: the available processors, ${DEFAULT-VALUE}).")
    int threads = Runtime.getRuntime().availableProcessors();

    @Option(names = {"-q", "--quiet"}, description = "No progress bar and no progress notes on standard error.")
    boolean quiet;
}
