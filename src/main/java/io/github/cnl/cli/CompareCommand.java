package io.github.cnl.cli;

import io.github.cnl.experiment.Axis;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.ResultWriter;
import io.github.cnl.experiment.Row;
import io.github.cnl.experiment.Schema;
import io.github.cnl.experiment.Study;
import io.github.cnl.experiment.Sweep;
import io.github.cnl.figures.ComparisonFigures;
import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code compare}: the learner side by side with nearest neighbour and damped least squares on the
 * same postures and goals: the comparison study of {@link ArmStudies#comparison}, run by the same
 * engine as {@code sweep} (resumable, sharded, parallel). Writes {@code compare.csv},
 * {@code plan.txt} and the figures ({@link ComparisonFigures}: {@code compare.png}, and
 * {@code attempts.png} for the closed loop at several attempt counts, {@code train.png} for several
 * learning-situation counts, {@code solved.png} for a robot's solve rates) into the output directory. A bad option is reported on one line of
 * stderr with exit code 2, before any work.
 */
@Command(name = "compare", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Compare the learner with nearest neighbour and damped least squares on the same data;"
                + " writes compare.csv, plan.txt, compare.png, and attempts.png (several --attempts), train.png"
                + " (several --train) and solved.png (a robot, --task urdf) when the rows call for them (resumable like"
                + " 'cnl sweep').",
            "Every method of an episode learns the same postures and answers the same goals: the method does not"
                + " enter the seed, and the seeds are those 'cnl sweep' gives the same joints, so the learner-kN0"
                + " rows equal the sweep's rows of k_N 0."})
final class CompareCommand implements Callable<Integer>, AxisOptions.Command {

    /** The chart's file name: the figure every comparison gets. */
    public static final String CHART_FILE = ComparisonFigures.COMPARE_FILE;

    @Spec
    private CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Output directory (default: cnl-compare in the working directory).")
    private Path out;

    @Option(names = "--episodes", paramLabel = "E", description = "Episodes per arm (default: ${DEFAULT-VALUE}).")
    private int episodes = 15;

    @Option(names = "--seed", paramLabel = "S", description = "Base seed (default: ${DEFAULT-VALUE}).")
    private long seed;

    @Option(names = "--shard", paramLabel = "i/N",
            description = "Run only part i of N of the episodes, for array jobs; join the parts with 'cnl merge'.")
    private String shard = "1/1";

    @Mixin
    private ExecutionOptions execution;

    private final AnswerMethods methods;

    /** A command to be run by picocli, comparing the built-in methods. */
    public CompareCommand() {
        this(AnswerMethods.builtIn());
    }

    /**
     * A command to be run by picocli, whose {@code --methods} reads a registry's methods.
     *
     * @param methods the registry
     */
    CompareCommand(AnswerMethods methods) {
        this.methods = Objects.requireNonNull(methods, "methods");
    }

    @Override
    public Schema schema() {
        return ArmStudies.comparisonSchema(methods);
    }

    @Override
    public String[] aliases(Axis<?> axis) {
        return axis == methods.axis() ? new String[] {"--methods"} : new String[0];
    }

    /** {@inheritDoc} */
    @Override
    public Grid.Builder defaults() {
        return ArmStudies.comparisonGrid(methods);
    }

    @Override
    public Grid.Builder completed(Grid.Builder grid, Set<String> given) {
        return ArmStudies.withRobotValues(grid, given);
    }

    /** @return the comparison study of the command's methods, with its chart */
    Study study() {
        return ArmStudies.comparison(methods, chartWriter());
    }

    /**
     * @return what draws the figures from a comparison's rows: {@value #CHART_FILE}, and beside it
     *     {@code attempts.png}, {@code train.png} and {@code solved.png} when the rows call for them
     *     ({@link ComparisonFigures})
     */
    public static ResultWriter chartWriter() {
        return new ResultWriter() {
            @Override
            public String fileName() {
                return CHART_FILE;
            }

            @Override
            public void write(Schema schema, List<Row> rows, Path file) throws IOException {
                if (!rows.isEmpty()) {
                    ComparisonFigures.writeAll(file.resolveSibling(schema.rowsFile()), file.toAbsolutePath().getParent());
                }
            }
        };
    }

    /**
     * Runs the comparison and writes its outputs.
     *
     * @return 0 on success
     * @throws ParameterException if an option is out of range or the output unusable (exit code 2)
     * @throws Exception if a file cannot be written (exit code 1)
     */
    @Override
    public Integer call() throws Exception {
        Plan plan;
        try {
            plan = new Plan(AxisOptions.read(spec, this).build(), SweepCommand.seeds(episodes, seed), Cli.shard(shard));
            if (plan.grid().cells().isEmpty()) {
                throw new IllegalArgumentException("--attempts gives no row: closed-loop executes k >= 1 times per"
                        + " goal (the other methods have their one row at 0); got --attempts "
                        + plan.grid().text(ArmAxes.ATTEMPTS));
            }
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), e.getMessage(), e);
        }
        Path dir = Cli.out(spec, out);
        Sweep.Outcome outcome;
        try (AutoCloseable logging = Cli.quietLogging(execution.quiet)) {
            outcome = SweepExecution.run(spec, study(), plan, dir, false, execution);
        }
        PrintWriter outWriter = spec.commandLine().getOut();
        outWriter.println("compare: " + outcome.rows().size() + " rows written to " + outcome.rowsFile() + " and "
                + String.join(", ", outcome.rows().isEmpty() ? List.of()
                        : ComparisonFigures.fileNames(outcome.rowsFile())) + " in " + dir);
        outWriter.flush();
        return 0;
    }
}
