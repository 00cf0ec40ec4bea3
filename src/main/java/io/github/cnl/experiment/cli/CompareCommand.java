package io.github.cnl.experiment.cli;

import io.github.cnl.experiment.ArmAxes;
import io.github.cnl.experiment.ArmStudies;
import io.github.cnl.experiment.Axis;
import io.github.cnl.experiment.ComparisonResult;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.MeanStd;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.ResultWriter;
import io.github.cnl.experiment.Row;
import io.github.cnl.experiment.Schema;
import io.github.cnl.experiment.Study;
import io.github.cnl.experiment.Sweep;
import io.github.cnl.experiment.figures.ComparisonFigure;
import java.awt.BasicStroke;
import java.awt.Color;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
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
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code compare}: the learner side by side with nearest neighbour and damped least squares on the
 * same postures and goals: the comparison study of {@link ArmStudies#comparison}, run by the same
 * engine as {@code sweep} (resumable, sharded, parallel). Writes {@code compare.csv},
 * {@code compare.png} and {@code plan.txt} into the output directory. A bad option is reported on
 * one line of stderr with exit code 2, before any work.
 *
 * <p>The chart ({@link #chart}) shows the mean goal error E_T in percent of the reachable diameter
 * against the number of joints, one line per method, with error bars of one sample standard
 * deviation of the experiences' mean errors.
 */
@Command(name = "compare", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Compare the learner with nearest neighbour and damped least squares on the same data;"
                + " writes compare.csv, compare.png and plan.txt (resumable like 'cnl sweep').",
            "Every method of an experience learns the same postures and answers the same goals: the method does not"
                + " enter the seed, and the seeds are those 'cnl sweep' gives the same joints, so the learner-kN0"
                + " rows equal the sweep's rows of k_N 0."})
public final class CompareCommand implements Callable<Integer>, AxisOptions.Command {

    /** The chart's width in pixels. */
    public static final int CHART_WIDTH = 900;
    /** The chart's height in pixels. */
    public static final int CHART_HEIGHT = 560;
    /** The chart's file name. */
    public static final String CHART_FILE = "compare.png";
    /** Line colours, one per method in order, repeated past the last. */
    private static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
        new Color(0xff7f0e), new Color(0x9467bd), new Color(0x8c564b), new Color(0x17becf)};

    @Spec
    private CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Output directory (default: cnl-compare in the working directory).")
    private Path out;

    @Option(names = "--episodes", paramLabel = "E", description = "Experiences per arm (default: ${DEFAULT-VALUE}).")
    private int episodes = 15;

    @Option(names = "--seed", paramLabel = "S", description = "Base seed (default: ${DEFAULT-VALUE}).")
    private long seed;

    @Option(names = "--shard", paramLabel = "i/N",
            description = "Run only part i of N of the experiences, for array jobs; join the parts with 'cnl merge'.")
    private String shard = "1/1";

    @Mixin
    private ExecutionOptions execution;

    /** A command to be run by picocli. */
    public CompareCommand() {
    }

    @Override
    public Schema schema() {
        return ArmStudies.comparisonSchema();
    }

    @Override
    public String[] aliases(Axis<?> axis) {
        return axis == ArmAxes.METHOD ? new String[] {"--methods"} : new String[0];
    }

    /** {@inheritDoc} */
    @Override
    public Grid.Builder defaults() {
        return ArmStudies.comparisonGrid();
    }

    /** @return the comparison study with its chart */
    public static Study study() {
        return ArmStudies.comparison(chartWriter());
    }

    /** @return what draws {@value #CHART_FILE} from a comparison's rows */
    public static ResultWriter chartWriter() {
        return new ResultWriter() {
            @Override
            public String fileName() {
                return CHART_FILE;
            }

            @Override
            public void write(Schema schema, List<Row> rows, Path file) throws IOException {
                if (!rows.isEmpty()) {
                    ComparisonFigure.write(file.resolveSibling(schema.rowsFile()), file);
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
                throw new IllegalArgumentException("--attempts gives no row: 0 is the rows of the methods that do"
                        + " not execute, k >= 1 those of closed-loop; got --attempts " + plan.grid().text(ArmAxes.COMPARE_ATTEMPTS));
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
                + dir.resolve(CHART_FILE));
        outWriter.flush();
        return 0;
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
