package io.github.cnl.experiment;

import picocli.CommandLine.Option;

/** Options on how experiences run: the thread count and the progress shown. */
final class ExecutionOptions {

    @Option(names = "--threads", paramLabel = "N",
            description = "Experiences run at once (default: the available processors, ${DEFAULT-VALUE}).")
    int threads = Runtime.getRuntime().availableProcessors();

    @Option(names = {"-q", "--quiet"}, description = "No progress (a bar on a terminal, a line every "
            + "few seconds elsewhere), no notes and no INFO log lines on standard error.")
    boolean quiet;
}
