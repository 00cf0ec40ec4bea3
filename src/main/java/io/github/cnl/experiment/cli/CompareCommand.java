package io.github.cnl.experiment.cli;

import io.github.cnl.arm.ComparisonResult;
import io.github.cnl.arm.GoalSampling;
import io.github.cnl.arm.InverseModelComparison;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;
import picocli.CommandLine.TypeConversionException;

/**
 * {@code compare}: the learner side by side with nearest neighbour and damped least squares on the
 * same postures and goals ({@link InverseModelComparison}); writes {@code compare.csv} and
 * {@code compare.png} into the output directory. A bad option is reported on one line of stderr
 * with exit code 2.
 */
@Command(name = "compare", mixinStandardHelpOptions = true,
        description = "Compare the learner with nearest neighbour and damped least squares on the same data;"
                + " writes compare.csv and compare.png.")
public final class CompareCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--joints", split = ",", paramLabel = "N",
            description = "numbers of joints, comma-separated (default: ${DEFAULT-VALUE})",
            defaultValue = "2,3,6,10,20,30")
    private List<Integer> joints;

    @Option(names = "--episodes", paramLabel = "E", defaultValue = "15",
            description = "experiences per arm (default: ${DEFAULT-VALUE})")
    private int episodes;

    @Option(names = "--train", paramLabel = "T", defaultValue = "1000",
            description = "training postures per experience (default: ${DEFAULT-VALUE})")
    private int train;

    @Option(names = "--exploit", paramLabel = "G", defaultValue = "200",
            description = "goals per experience (default: ${DEFAULT-VALUE})")
    private int exploit;

    @Option(names = "--precision", paramLabel = "RHO", defaultValue = "0.03",
            description = "the learners' precision range, in (0, 1] (default: ${DEFAULT-VALUE})")
    private double precision;

    @Option(names = "--best-neighborhood", split = ",", paramLabel = "N=KN",
            description = "best neighbourhood multiplier per number of joints, e.g. 2=4,3=4;"
                    + " arms not listed get 8")
    private Map<Integer, Double> bestNeighborhood;

    @Option(names = "--seed", paramLabel = "S", defaultValue = "0",
            description = "base seed (default: ${DEFAULT-VALUE})")
    private long seed;

    @Option(names = "--goals", paramLabel = "area|radius", defaultValue = "area",
            converter = GoalSamplingConverter.class,
            description = "goals uniform over the area or over the radius (default: ${DEFAULT-VALUE})")
    private GoalSampling goals;

    @Option(names = "--threads", paramLabel = "K", defaultValue = "1",
            description = "worker threads (default: ${DEFAULT-VALUE})")
    private int threads;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "experiments/baselines",
            description = "output directory (default: ${DEFAULT-VALUE})")
    private Path out;

    /** Reads {@code area} or {@code radius}, in any case. */
    static final class GoalSamplingConverter implements ITypeConverter<GoalSampling> {
        @Override
        public GoalSampling convert(String value) {
            return switch (value.toLowerCase(Locale.ROOT)) {
                case "area" -> GoalSampling.AREA;
                case "radius" -> GoalSampling.RADIUS;
                default -> throw new TypeConversionException("goals must be area or radius, got '" + value + "'");
            };
        }
    }

    /** A command to be run by picocli. */
    public CompareCommand() {
    }

    /**
     * Runs the comparison and writes its outputs.
     *
     * @return 0 on success, 1 if an output cannot be written
     * @throws ParameterException if an option is out of range (exit code 2)
     */
    @Override
    public Integer call() {
        InverseModelComparison comparison = comparison();
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter outWriter = spec.commandLine().getOut();
        List<ComparisonResult> rows;
        try {
            rows = comparison.writeOutputs(out);
        } catch (IOException e) {
            err.println("compare: cannot write to " + out + ": " + e.getMessage());
            err.flush();
            return 1;
        }
        outWriter.println("compare: " + rows.size() + " rows written to "
                + out.resolve(InverseModelComparison.CSV_FILE) + " and "
                + out.resolve(InverseModelComparison.CHART_FILE));
        outWriter.flush();
        return 0;
    }

    private InverseModelComparison comparison() {
        try {
            Map<Integer, Double> best = bestNeighborhood == null ? Map.of() : new TreeMap<>(bestNeighborhood);
            return InverseModelComparison.builder()
                    .joints(joints)
                    .episodes(episodes)
                    .trainingSize(train)
                    .goals(exploit)
                    .goalSampling(goals)
                    .seed(seed)
                    .threads(threads)
                    .methods(InverseModelComparison.standardMethods(precision, best))
                    .build();
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), e.getMessage(), e);
        }
    }
}
