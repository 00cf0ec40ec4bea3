package io.github.cnl.cli;

import picocli.CommandLine.Option;

/** Options on how episodes run: the thread count and the progress shown. */
public final class ExecutionOptions {

    /** Episodes run at once. */
    @Option(names = "--threads", paramLabel = "N",
            description = "Episodes run at once (default: the available processors, ${DEFAULT-VALUE}).")
    public int threads = Runtime.getRuntime().availableProcessors();

    /** Whether progress, notes and INFO log lines are left out. */
    @Option(names = {"-q", "--quiet"}, description = "No progress (a bar on a terminal, a line every "
            + "few seconds elsewhere), no notes and no INFO log lines on standard error.")
    public boolean quiet;
}
