package io.github.cnl.experiment.cli;

import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.experiment.ListOption;
import io.github.cnl.experiment.ParameterGrid;
import io.github.cnl.experiment.SeedPlan;
import picocli.CommandLine.Option;

/**
 * The grid options of a sweep: each a comma-separated list of values or ranges {@code start:end:step}
 * (e.g. {@code 0:16:2}); the defaults are the paper's single values.
 */
final class GridOptions {

    @Option(names = "--joints", paramLabel = "LIST", description = "Joint counts (default: ${DEFAULT-VALUE}).")
    String joints = "3";

    @Option(names = "--arm-length", paramLabel = "LIST", description = "Total arm lengths (default: ${DEFAULT-VALUE}).")
    String armLength = "50";

    @Option(names = "--precision", paramLabel = "LIST",
            description = "Precision ranges ρ, in (0, 1] (default: ${DEFAULT-VALUE}).")
    String precision = "0.03";

    @Option(names = "--neighborhood", paramLabel = "LIST",
            description = "Neighbourhood multipliers k_N >= 0, 0 = no cooperation (default: ${DEFAULT-VALUE}).")
    String neighborhood = "0";

    @Option(names = "--error-margin", paramLabel = "LIST", description = "Error margins ε > 0 (default: ${DEFAULT-VALUE}).")
    String errorMargin = "1";

    @Option(names = "--endogenous-weight", paramLabel = "LIST",
            description = "Weights of endogenous situations, in (0, 1) (default: ${DEFAULT-VALUE}).")
    String endogenousWeight = "0.1";

    @Option(names = "--train", paramLabel = "LIST", description = "Learning cycles (default: ${DEFAULT-VALUE}).")
    String train = "1000";

    @Option(names = "--exploit", paramLabel = "LIST", description = "Exploitation cycles (default: ${DEFAULT-VALUE}).")
    String exploit = "200";

    @Option(names = "--goals", paramLabel = "LIST",
            description = "Goal sampling: area (uniform over the reachable area) or radius (uniform radius)"
                    + " (default: ${DEFAULT-VALUE}).")
    String goals = "area";

    @Option(names = "--episodes", paramLabel = "N", description = "Experiences per cell (default: ${DEFAULT-VALUE}).")
    int episodes = 15;

    @Option(names = "--seed", paramLabel = "SEED",
            description = "Base seed; each experience's seed derives from it, its cell and its number"
                    + " (default: ${DEFAULT-VALUE}).")
    long seed;

    /** @return the grid, every list parsed and every value checked */
    ParameterGrid grid() {
        return ParameterGrid.builder()
                .joints(ListOption.ints("--joints", joints))
                .armLengths(ListOption.doubles("--arm-length", armLength))
                .precisions(ListOption.doubles("--precision", precision))
                .neighborhoods(ListOption.doubles("--neighborhood", neighborhood))
                .errorMargins(ListOption.doubles("--error-margin", errorMargin))
                .endogenousWeights(ListOption.doubles("--endogenous-weight", endogenousWeight))
                .trains(ListOption.ints("--train", train))
                .exploits(ListOption.ints("--exploit", exploit))
                .goals(ListOption.enums("--goals", goals, GoalSampling.class))
                .build();
    }

    /** @return the seed plan */
    SeedPlan seeds() {
        if (episodes < 1) {
            throw new IllegalArgumentException("--episodes must be >= 1, got " + episodes);
        }
        return new SeedPlan(seed, episodes);
    }
}
