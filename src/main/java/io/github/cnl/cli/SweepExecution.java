package io.github.cnl.cli;

import io.github.cnl.experiment.CellSummary;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.PlannedEpisode;
import io.github.cnl.experiment.ResultTable;
import io.github.cnl.experiment.Study;
import io.github.cnl.experiment.Sweep;
import io.github.cnl.studies.EpisodeBudget;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import picocli.CommandLine.Model.CommandSpec;

/**
 * Runs a plan for a command: checks everything first (options, the memory its episodes may need
 * ({@link EpisodeBudget}), output, lock, the plan already in the directory), then runs, then prints the summary table of every row in the directory.
 */
public final class SweepExecution {

    private SweepExecution() {
    }

    /**
     * Prepares and runs a plan.
     *
     * @param spec the command, for its streams and usage errors
     * @param study the study
     * @param plan what to run
     * @param out the output directory
     * @param fresh whether to replace the rows already there instead of resuming
     * @param options threads and quietness
     * @return what was done
     * @throws IOException if a file cannot be read or written
     * @throws InterruptedException if the run is interrupted
     */
    public static Sweep.Outcome run(CommandSpec spec, Study study, Plan plan, Path out, boolean fresh,
            ExecutionOptions options) throws IOException, InterruptedException {
        Cli.checkThreads(spec, options.threads);
        Sweep prepared;
        try {
            List<PlannedEpisode> planned = plan.episodes();
            EpisodeBudget.check(planned.stream().map(PlannedEpisode::cell).distinct().toList(),
                    Math.min(options.threads, planned.size()));
            prepared = Sweep.prepare(study, plan, out, fresh);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        try (prepared) {
            prepared.notes().forEach(n -> Cli.warn(spec, n));
            int reused = prepared.requested().size() - prepared.missing().size();
            Cli.note(spec, options.quiet, "running " + prepared.missing().size() + " of " + prepared.requested().size()
                    + " episodes on " + Math.max(1, Math.min(options.threads, prepared.missing().size()))
                    + " threads into " + out + (reused > 0 ? " (" + reused + " already there)" : "")
                    + (plan.shard().isWhole() ? "" : ", shard " + plan.shard()));
            Sweep.Outcome outcome = prepared.run(options.threads, Cli.progress(spec, options.quiet));
            PrintWriter stdout = spec.commandLine().getOut();
            stdout.print(ResultTable.cells(CellSummary.byCell(outcome.rows())));
            stdout.println(Cli.label(outcome.rowsFile()) + outcome.rowsFile());
            outcome.outputs().forEach(f -> stdout.println(Cli.label(f) + f));
            stdout.flush();
            return outcome;
        }
    }
}
