package io.github.cnl.experiment.cli;

import io.github.cnl.experiment.ExperienceRunner;
import io.github.cnl.experiment.ParameterGrid;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.SweepSpec;
import java.nio.file.Path;
import java.util.Objects;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code cnl sweep}: every cell of a grid, several experiences each, in parallel, resumable. */
@Command(name = "sweep", header = "Run a parameter grid in parallel into episodes.csv and summary.csv (resumable).",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Runs every cell of a parameter grid, --episodes experiences each, in parallel.",
            "Writes DIR/episodes.csv (one row per experience, appended as they finish) and DIR/summary.csv.",
            "Rerun with the same --out to resume: finished experiences are kept, only missing ones run.",
            "Lists: comma-separated values or ranges start:end:step, e.g. --joints 2,3,6 --neighborhood 0:16:2."})
public final class SweepCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    GridOptions grid;

    @Option(names = "--out", paramLabel = "DIR", description = "Output directory (required).")
    Path out;

    @Option(names = "--shard", paramLabel = "i/N",
            description = "Run only part i of N of the experiences (1 <= i <= N), for array jobs;"
                    + " join the parts with 'cnl merge'.")
    String shard = "1/1";

    @Mixin
    ExecutionOptions execution;

    private final ExperienceRunner runner;

    /** @param runner runs one experience */
    public SweepCommand(ExperienceRunner runner) {
        this.runner = Objects.requireNonNull(runner, "runner");
    }

    /** Runs the sweep; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        Cli.requireOut(spec, out);
        SweepSpec sweep;
        try {
            ParameterGrid cells = grid.grid();
            SeedPlan seeds = grid.seeds();
            ShardSpec part;
            try {
                part = ShardSpec.parse(shard);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException("--" + e.getMessage(), e);
            }
            sweep = new SweepSpec(cells, seeds, part);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        SweepExecution.run(spec, sweep, out, false, execution, runner);
        return 0;
    }
}
