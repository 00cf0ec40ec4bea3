package io.github.cnl.experiment.cli;

import io.github.cnl.experiment.ExperienceRunner;
import io.github.cnl.experiment.ResultTable;
import io.github.cnl.experiment.Sweep;
import io.github.cnl.experiment.SweepSpec;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import picocli.CommandLine.Model.CommandSpec;

/** Runs a sweep for a command: checks everything first, then runs, then prints the summary table. */
final class SweepExecution {

    private SweepExecution() {
    }

    /**
     * Prepares and runs a sweep.
     *
     * @param spec the command, for its streams and usage errors
     * @param sweep what to run
     * @param out the output directory
     * @param fresh whether to replace the rows already there instead of resuming
     * @param options threads and quietness
     * @param runner runs one experience
     * @return what was done
     */
    static Sweep.Outcome run(CommandSpec spec, SweepSpec sweep, Path out, boolean fresh, ExecutionOptions options,
            ExperienceRunner runner) throws IOException, InterruptedException {
        Cli.checkThreads(spec, options.threads);
        Sweep prepared;
        try {
            prepared = Sweep.prepare(sweep, out, fresh);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        int reused = prepared.requested().size() - prepared.missing().size();
        Cli.note(spec, options.quiet, "running " + prepared.missing().size() + " of " + prepared.requested().size()
                + " experiences on " + Math.max(1, Math.min(options.threads, prepared.missing().size()))
                + " threads" + (reused > 0 ? " (" + reused + " already in " + out + ")" : "")
                + (sweep.shard().isWhole() ? "" : ", shard " + sweep.shard()));
        Sweep.Outcome outcome = prepared.run(runner, options.threads, Cli.progress(spec, options.quiet));
        PrintWriter stdout = spec.commandLine().getOut();
        stdout.print(ResultTable.cells(outcome.summaries()));
        stdout.println("episodes: " + outcome.episodesFile());
        stdout.println("summary:  " + outcome.summaryFile());
        stdout.flush();
        return outcome;
    }
}
