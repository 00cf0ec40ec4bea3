package io.github.cnl.cli;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.figures.FigureWriter;
import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.ArmTaskKind;
import io.github.cnl.studies.ExploitationMethod;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code cnl demo}: a short arm study, without and with cooperation. After the table it says what
 * its error column measures: the goal error in % of the reach diameter 2L (the CSV files hold the
 * same error as a fraction).
 */
@Command(name = "demo", header = "A short arm demo: 3 joints without and with cooperation, in a few seconds.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "A short arm study: a 3-joint arm learnt from 1000 postures, without cooperation "
                + "(neighbourhood 0) and with it (neighbourhood 8), precision 0.03, 3 episodes each. "
                + "Prints the goal error table (error %%: the mean distance from the goal to the end effector, "
                + "in %% of the reach diameter 2L = 100 length units) and writes OUT/episodes.csv and "
                + "OUT/summary.csv afresh, where errors are fractions (0.0148 for 1.48 %%), and the figures, "
                + "with a picture of one learnt arm.")
public final class DemoCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", description = "Output directory (default: cnl-demo in the working directory).")
    Path out;

    @Option(names = "--task", paramLabel = "TASK",
            description = "planar (the paper's arm, 3 joints) or spatial (the 3-D arm, 4 joints) (default: planar).")
    String task = "planar";

    /** Described by the registry's exploitations ({@link #describeExploitations}). */
    @Option(names = "--exploitation", paramLabel = "VALUE", description = "How goals are answered.")
    String exploitation = "paper";

    @Option(names = "--attempts", paramLabel = "VALUE",
            description = "Executions per goal: 0 = the answer is not executed (open loop), k >= 1 = a closed loop"
                    + " of k executions (--exploitation jacobian) (default: 0).")
    String attempts = "0";

    @Mixin
    ExecutionOptions execution;

    private final AnswerMethods methods;
    private final Optional<FigureWriter> figures;

    /**
     * A demo that runs its episodes by a registry's exploitations and draws with {@code figures}.
     *
     * @param methods the exploitations {@code --exploitation} reads
     * @param figures draws the figures, if the figures are available
     */
    public DemoCommand(AnswerMethods methods, Optional<FigureWriter> figures) {
        this.methods = Objects.requireNonNull(methods, "methods");
        this.figures = Objects.requireNonNull(figures, "figures");
    }

    /**
     * Describes {@code --exploitation} by the registry's exploitations, as {@code sweep} does: their
     * names and what each does, the first registered being the default.
     *
     * @param spec the demo's command specification, made from this instance
     */
    void describeExploitations(CommandSpec spec) {
        OptionSpec option = spec.findOption("--exploitation");
        spec.remove(option);
        spec.addOption(option.toBuilder().description(methods.exploitationAxis().description() + " (default: "
                + methods.exploitationAxis().format(methods.exploitationAxis().defaultValue()) + ").").build());
    }

    /** {@return the demo's plan: 3 joints, k_N 0 and 8, ρ 0.03, 3 episodes per cell, seed 0} */
    public static Plan demoPlan() {
        return demoPlan(ArmTaskKind.PLANAR);
    }

    /**
     * {@return the demo's plan: 3 joints for the planar arm, 4 for the spatial one, k_N 0 and 8, ρ 0.03,
     *     3 episodes per cell, seed 0}
     *
     * @param kind the arm of the demo
     */
    public static Plan demoPlan(ArmTaskKind kind) {
        return demoPlan(kind, AnswerMethods.PAPER_EXPLOITATION, 0);
    }

    /**
     * {@return {@link #demoPlan(ArmTaskKind)} with that exploitation and attempts}
     *
     * @param kind the arm of the demo
     * @param exploitation how goals are answered, a built-in exploitation
     * @param attempts executions per goal, &ge; 0 (0: not executed)
     * @throws IllegalArgumentException if attempts is negative
     */
    public static Plan demoPlan(ArmTaskKind kind, ExploitationMethod exploitation, int attempts) {
        return demoPlan(AnswerMethods.builtIn(), kind, exploitation, attempts);
    }

    private static Plan demoPlan(AnswerMethods methods, ArmTaskKind kind, ExploitationMethod exploitation,
            int attempts) {
        int joints = kind == ArmTaskKind.PLANAR ? 3 : 4;
        return new Plan(ArmStudies.sweepGrid(methods).value(ArmAxes.TASK, kind)
                .value(methods.exploitationAxis(), exploitation).value(ArmAxes.ATTEMPTS, attempts).values(ArmAxes.JOINTS, List.of(joints))
                .values(ArmAxes.PRECISION, List.of(0.03)).values(ArmAxes.NEIGHBORHOOD, List.of(0.0, 8.0)).build(),
                new SeedPlan(0, 3), ShardSpec.WHOLE);
    }

    /** What the table's error column measures, printed under it. */
    static final String ERROR_NOTE = "error %: mean goal error, the distance from the goal to the end effector in %"
            + " of the reach diameter 2L = 100 (arm length L = 50); ± std: over the episodes;"
            + " the CSV files hold the same errors as fractions (0.0148 for 1.48 %)";

    /** Runs the demo; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        ArmTaskKind kind;
        Plan plan;
        try {
            kind = ArmAxes.TASK.parse(task);
            plan = demoPlan(methods, kind, methods.exploitationAxis().parse(exploitation.trim()),
                    ArmAxes.ATTEMPTS.parse(attempts.trim()));
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        Path out = Cli.out(spec, this.out);
        try (AutoCloseable logging = Cli.quietLogging(execution.quiet)) {
            SweepExecution.run(spec, ArmStudies.sweep(methods), plan, out, true, execution);
            spec.commandLine().getOut().println(ERROR_NOTE);
            spec.commandLine().getOut().flush();
            if (figures.isPresent()) {
                Cli.drawFigures(spec, figures.get(), out, out.resolve("figures"));
                Cell cell = pictured(plan);
                long seed = plan.seeds().seed(cell, 0);
                if (kind == ArmTaskKind.PLANAR) {
                    Cli.drawArm(spec, cell, seed, out.resolve("figures"), "arm-3-joints-kN8");
                } else if (drawsSpatialArm(cell)) {
                    Cli.drawSpatialArm(spec, cell, seed, out.resolve("figures"),
                            "arm-" + cell.get(ArmAxes.JOINTS) + "-joints-spatial-kN8.png");
                } else {
                    spec.commandLine().getOut().println("arm:      not drawn: the 3-D arm's picture shows the"
                            + " paper's exploitation only, not --exploitation "
                            + AnswerMethods.exploitationOf(cell).name());
                }
            }
        }
        return 0;
    }

    /**
     * {@return whether its 3-D picture shows its own answers ({@link ExploitationMethod#drawsSpatialArm()}:
     *     the paper's exploitation's; for another the demo says it does not draw it)}
     *
     * @param cell the demo's pictured cell of the spatial arm
     */
    public static boolean drawsSpatialArm(Cell cell) {
        return AnswerMethods.exploitationOf(cell).drawsSpatialArm();
    }

    /**
     * {@return the cell whose first row's learnt arm the demo draws: the one with cooperation (k_N 8)}
     *
     * @param plan the demo's plan
     */
    public static Cell pictured(Plan plan) {
        return plan.episodes().stream().map(e -> e.cell()).filter(c -> c.get(ArmAxes.NEIGHBORHOOD) > 0)
                .findFirst().orElseThrow();
    }
}
