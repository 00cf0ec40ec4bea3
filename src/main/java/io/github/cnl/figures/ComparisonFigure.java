package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
import io.github.cnl.experiment.CsvTable;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * A comparison's {@code compare.csv} as a picture ({@code compare.png}): the mean goal error in %
 * of the reach diameter against the number of joints, one line per method under a human label
 * (the CSV keeps its code names), error bars of one sample standard deviation of the episodes'
 * mean errors, and a subtitle saying how many episodes each point averages. The CSV is read by
 * header name; it needs the columns {@code method}, {@code joints}, {@code episode} and
 * {@code mean_error} (a fraction), and when it has a column {@code attempts}, rows with attempts
 * &gt; 0 are drawn as one line per method and number of attempts. When it has a column
 * {@code train} with several learning-situation counts, the figure shows one of them only
 * ({@link ComparisonRow#shownTrain}: 1000 when present) and its subtitle says so; the others are
 * drawn against the learning situations by {@link TrainFigure}.
 */
final class ComparisonFigure {

    /** Picture width in pixels. */
    public static final int WIDTH = 900;
    /** Picture height in pixels. */
    public static final int HEIGHT = 600;

    /** The methods in the order they are drawn, with their labels; others follow, alphabetically. */
    private static final Map<String, String> LABELS = labels();
    private static final double DODGE = 0.25;
    private static final double AXIS_MARGIN = 0.03;

    private ComparisonFigure() {
    }

    private static Map<String, String> labels() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("nearest-neighbour", "nearest neighbour (the data only)");
        m.put("learner-kN0", "cnl without cooperation (k_N = 0)");
        m.put("learner-kN-best", "cnl with cooperation (best k_N per arm)");
        m.put("learner", "cnl, the paper's exploitation");
        m.put("jacobian", "cnl, Jacobian exploitation");
        m.put("closed-loop", "cnl, closed loop");
        m.put("damped-least-squares", "damped least squares (needs the arm's model)");
        return Map.copyOf(m);
    }

    /**
     * @param method a method's name in {@code compare.csv}
     * @return its label in the legend: words for the project's methods, the name with spaces for
     *     hyphens otherwise
     */
    static String label(String method) {
        Objects.requireNonNull(method, "method");
        String known = LABELS.get(method);
        return known != null ? known : method.replace('-', ' ');
    }

    /**
     * @param method a method's name in {@code compare.csv}
     * @return its place in the figures' order: the project's methods first, in a fixed order
     */
    static int rank(String method) {
        List<String> order = List.of("nearest-neighbour", "learner-kN0", "learner-kN-best", "learner", "jacobian",
                "closed-loop", "damped-least-squares");
        int i = order.indexOf(method);
        return i < 0 ? order.size() : i;
    }

    /**
     * Reads {@code compare.csv} and writes the figure.
     *
     * @param compareCsv the comparison's CSV file (columns in any order)
     * @param png the PNG file (parent folders are created; an existing file is replaced)
     * @return {@code png}
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     * @throws IllegalArgumentException if the file does not exist, has no row, lacks a column or holds
     *     a field that is not a number where one is needed
     * @throws IOException if reading or writing fails
     */
    public static Path write(Path compareCsv, Path png) throws IOException {
        JFreeChartCheck.require();
        Objects.requireNonNull(compareCsv, "compareCsv");
        Objects.requireNonNull(png, "png");
        return PngFiles.save(chart(ComparisonRow.read(CsvTable.read(compareCsv)),
                ComparisonProtocol.beside(compareCsv)), WIDTH, HEIGHT, png);
    }

    /** One line of the figure: a method, and the number of attempts for methods that execute. */
    record Line(String method, int attempts) {

        /** Lines in the figures' order: methods by rank, then by name, then by attempts. */
        static final Comparator<Line> ORDER = Comparator.comparingInt((Line l) -> rank(l.method()))
                .thenComparing(Line::method).thenComparingInt(Line::attempts);

        /** @return its legend label */
        String label() {
            return ComparisonFigure.label(method) + (attempts > 0 ? ", after " + attempts
                    + (attempts == 1 ? " attempt" : " attempts") : "");
        }
    }

    static JFreeChart chart(CsvTable table) {
        return chart(ComparisonRow.read(table));
    }

    /**
     * @param all a comparison's rows, at least one
     * @return the figure, drawn at {@link ComparisonRow#shownTrain} learning situations when the
     *     rows hold several counts (the subtitle says so)
     */
    static JFreeChart chart(List<ComparisonRow> all) {
        return chart(all, new ComparisonProtocol(Map.of()));
    }

    /**
     * @param all a comparison's rows, at least one
     * @param protocol the plan beside the rows: its task and goals open the subtitle
     * @return the figure, as {@link #chart(List)} draws it
     */
    static JFreeChart chart(List<ComparisonRow> all, ComparisonProtocol protocol) {
        PngFiles.headless();
        double train = ComparisonRow.shownTrain(all);
        List<ComparisonRow> rows = ComparisonRow.at(all, train);
        Map<Line, Map<Double, List<Double>>> lines = new TreeMap<>(Line.ORDER);
        for (ComparisonRow row : rows) {
            lines.computeIfAbsent(new Line(row.method(), row.attempts()), l -> new TreeMap<>())
                    .computeIfAbsent(row.joints(), j -> new ArrayList<>()).add(row.errorPercent());
        }
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        List<Double> joints = new ArrayList<>();
        int fewest = Integer.MAX_VALUE;
        int most = 0;
        int index = 0;
        for (Map.Entry<Line, Map<Double, List<Double>>> e : lines.entrySet()) {
            double offset = (index++ - (lines.size() - 1) / 2.0) * DODGE;
            YIntervalSeries series = new YIntervalSeries(e.getKey().label(), false, true);
            for (Map.Entry<Double, List<Double>> point : e.getValue().entrySet()) {
                Spread spread = Spread.of(point.getValue());
                series.add(point.getKey() + offset, spread.mean(), spread.mean() - spread.std(),
                        spread.mean() + spread.std());
                if (!joints.contains(point.getKey())) {
                    joints.add(point.getKey());
                }
                fewest = Math.min(fewest, spread.count());
                most = Math.max(most, spread.count());
            }
            data.addSeries(series);
        }
        double[] ticks = joints.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        String described = protocol.describe(ComparisonRow.trains(all).size() < 2 ? train : 0);
        return render(data, ticks, (described.isEmpty() ? "" : described + "\n") + subtitle(fewest, most)
                + trainNote(all, train));
    }

    /**
     * @param fewest the fewest episodes of a point
     * @param most the most episodes of a point
     * @return "mean ± std over 15 episodes per point"
     */
    static String episodes(int fewest, int most) {
        String count = fewest == most ? Integer.toString(most) : fewest + " to " + most;
        return "mean \u00b1 std over " + count + (most == 1 ? " episode" : " episodes") + " per point";
    }

    private static String subtitle(int fewest, int most) {
        return episodes(fewest, most) + "; every method learns the same postures and answers the same goals";
    }

    /**
     * @param all every row
     * @param train the learning situations drawn
     * @return nothing when the rows hold one count, else a second line saying which is drawn
     */
    static String trainNote(List<ComparisonRow> all, double train) {
        List<Double> trains = ComparisonRow.trains(all);
        if (trains.size() < 2) {
            return "";
        }
        return "\nat " + Columns.number(train) + " learning situations only; the rows also hold "
                + trains.stream().filter(t -> t != train).map(Columns::number).reduce((a, b) -> a + ", " + b)
                        .orElse("") + " (see " + TrainFigure.FILE + ")";
    }

    private static JFreeChart render(YIntervalSeriesCollection data, double[] joints, String subtitle) {
        return Drawing.render(data, joints, subtitle);
    }

    /**
     * The axes, renderer and chart. Only this nested class refers to JFreeChart's class hierarchy, so the enclosing class
     * loads without JFreeChart and its entry points can say what is missing ({@link JFreeChartCheck}).
     */
    private static final class Drawing {

        private Drawing() {
        }

        static JFreeChart render(YIntervalSeriesCollection data, double[] joints, String subtitle) {
            NumberAxis xAxis = new ValueTicksAxis(Columns.axisLabel("joints"), joints);
            NumberAxis yAxis = new NumberAxis(Columns.axisLabel("mean_error"));
            xAxis.setAutoRangeIncludesZero(false);
            yAxis.setAutoRangeIncludesZero(true);
            ChartStyle.margins(AXIS_MARGIN, xAxis, yAxis);
            XYErrorRenderer renderer = ChartStyle.errorBars(8, data.getSeriesCount());
            XYPlot plot = new XYPlot(data, xAxis, yAxis, renderer);
            JFreeChart chart = new JFreeChart("Inverse kinematics: goal error by method", ChartStyle.TITLE, plot, true);
            return ChartStyle.apply(chart, subtitle);
        }
    }
}
