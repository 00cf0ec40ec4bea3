package io.github.cnl.experiment.cli;

import io.github.cnl.tasks.arm.ComparisonResult;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.InverseModelComparison;
import io.github.cnl.experiment.MeanStd;
import io.github.cnl.experiment.figures.ComparisonFigure;
import java.awt.BasicStroke;
import java.awt.Color;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import java.util.concurrent.Callable;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;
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
 *
 * <p>The chart ({@link #chart}) shows the mean goal error E_T in percent of the reachable diameter
 * against the number of joints, one line per method, with error bars of one sample standard
 * deviation of the experiences' mean errors.
 */
@Command(name = "compare", mixinStandardHelpOptions = true,
        description = "Compare the learner with nearest neighbour and damped least squares on the same data;"
                + " writes compare.csv and compare.png.")
public final class CompareCommand implements Callable<Integer> {

    /** The chart's width in pixels. */
    public static final int CHART_WIDTH = 900;
    /** The chart's height in pixels. */
    public static final int CHART_HEIGHT = 560;
    /** Line colours, one per method in order, repeated past the last. */
    private static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
        new Color(0xff7f0e), new Color(0x9467bd), new Color(0x8c564b), new Color(0x17becf)};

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

    @Option(names = "--threads", paramLabel = "K",
            description = "worker threads (default: the available processors, ${DEFAULT-VALUE})")
    private int threads = Runtime.getRuntime().availableProcessors();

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
            rows = comparison.writeOutputs(out, (r, png) -> ComparisonFigure.write(out.resolve(InverseModelComparison.CSV_FILE), png));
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

    /**
     * Writes {@link #chart} as a PNG of {@value #CHART_WIDTH}×{@value #CHART_HEIGHT} pixels,
     * replacing the file; works headless.
     *
     * @param rows the rows of a comparison, at least one
     * @param file the PNG file
     * @throws IOException if the file cannot be written
     */
    public static void writeChart(List<ComparisonResult> rows, Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        ChartUtils.saveChartAsPNG(file.toFile(), chart(rows), CHART_WIDTH, CHART_HEIGHT);
    }

    /**
     * @param rows the rows of a comparison, at least one
     * @return mean E_T (%) against joints, one line per method in order of first appearance, with
     *     error bars of one sample standard deviation over the experiences
     * @throws IllegalArgumentException if there is no row
     */
    public static JFreeChart chart(List<ComparisonResult> rows) {
        Objects.requireNonNull(rows, "rows");
        if (rows.isEmpty()) {
            throw new IllegalArgumentException("rows must hold >= 1 row, got 0");
        }
        Map<String, Map<Integer, List<Double>>> byMethod = new LinkedHashMap<>();
        for (ComparisonResult r : rows) {
            byMethod.computeIfAbsent(r.method(), m -> new TreeMap<>())
                    .computeIfAbsent(r.joints(), n -> new ArrayList<>()).add(r.meanError() * 100);
        }
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        byMethod.forEach((method, byJoints) -> {
            YIntervalSeries series = new YIntervalSeries(method);
            byJoints.forEach((n, errors) -> {
                MeanStd m = MeanStd.of(errors.stream().mapToDouble(Double::doubleValue).toArray());
                series.add(n, m.mean(), m.mean() - m.std(), m.mean() + m.std());
            });
            data.addSeries(series);
        });
        NumberAxis x = new NumberAxis("joints");
        x.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        x.setAutoRangeIncludesZero(false);
        x.setLowerMargin(0.05);
        x.setUpperMargin(0.05);
        NumberAxis y = new NumberAxis("goal error E_T (% of the reachable diameter)");
        y.setAutoRangeIncludesZero(true);
        XYErrorRenderer renderer = new XYErrorRenderer();
        renderer.setDrawXError(false);
        renderer.setDefaultLinesVisible(true);
        renderer.setDefaultShapesVisible(true);
        renderer.setCapLength(6);
        for (int s = 0; s < data.getSeriesCount(); s++) {
            renderer.setSeriesStroke(s, new BasicStroke(2f));
            renderer.setSeriesPaint(s, PALETTE[s % PALETTE.length]);
            renderer.setSeriesLinesVisible(s, true);
        }
        XYPlot plot = new XYPlot(data, x, y, renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart("Inverse kinematics: goal error by method",
                JFreeChart.DEFAULT_TITLE_FONT, plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        return chart;
    }
}
