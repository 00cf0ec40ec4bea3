package io.github.cnl.cli;

import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.AnswerMethods;
import java.nio.file.Path;
import java.util.Objects;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code cnl sweep}: every cell of a grid, several episodes each, in parallel, resumable. */
@Command(name = "sweep", header = "Run a parameter grid in parallel into episodes.csv and summary.csv (resumable).",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Runs every cell of a parameter grid, --episodes times each, in parallel.",
            "Writes DIR/episodes.csv (one row per episode, appended as they finish), DIR/summary.csv (every row"
                + " of episodes.csv averaged by cell) and DIR/plan.txt (the grid, seed and episodes it was made with).",
            "Rerun with the same options and --out to resume: finished episodes are kept, only missing ones run;"
                + " a row cut off by a killed run runs again. Another grid or --seed into the same --out is refused;"
                + " more --episodes adds the missing ones, fewer keeps the rows there.",
            "Lists: comma-separated values or ranges start:end:step, e.g. --joints 2,3,6 --neighborhood 0:16:2.",
            "Only --joints, --arm-length and --task (when spatial) enter the seeds: cells that differ in the other"
                + " options learn the same postures and answer the same goals."})
final class SweepCommand implements Callable<Integer>, SweepAxisCommand {

    @Spec
    CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Output directory (default: cnl-sweep in the working directory).")
    Path out;

    @Option(names = "--episodes", paramLabel = "N", description = "Episodes per cell (default: ${DEFAULT-VALUE}).")
    int episodes = 15;

    @Option(names = "--seed", paramLabel = "SEED",
            description = "Base seed; each episode's seed derives from it, its number and the seed axes"
                    + " (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--shard", paramLabel = "i/N",
            description = "Run only part i of N of the episodes (1 <= i <= N), for array jobs;"
                    + " join the parts with 'cnl merge'.")
    String shard = "1/1";

    @Mixin
    ExecutionOptions execution;

    private final AnswerMethods methods;

    /** @param methods the exploitations {@code --exploitation} reads */
    public SweepCommand(AnswerMethods methods) {
        this.methods = Objects.requireNonNull(methods, "methods");
    }

    @Override
    public AnswerMethods methods() {
        return methods;
    }

    /** Runs the sweep; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        Plan plan;
        try {
            plan = new Plan(AxisOptions.read(spec, this).build(), seeds(episodes, seed), Cli.shard(shard));
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        try (AutoCloseable logging = Cli.quietLogging(execution.quiet)) {
            SweepExecution.run(spec, ArmStudies.sweep(methods), plan, Cli.out(spec, out), false, execution);
        }
        return 0;
    }

    /** The seed plan of {@code --episodes} and {@code --seed}, checked. */
    static SeedPlan seeds(int episodes, long seed) {
        if (episodes < 1) {
            throw new IllegalArgumentException("--episodes must be >= 1, got " + episodes);
        }
        return new SeedPlan(seed, episodes);
    }
}
