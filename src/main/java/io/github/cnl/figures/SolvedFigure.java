package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
import java.awt.Color;
import java.awt.Paint;
import java.awt.geom.Line2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * A robot's comparison's {@code solved.png}: the share of goals solved within 1 mm (%, a linear axis
 * from 0 to 100) against the executions per goal k. The closed loop is one line per
 * learning-situation count (x = its attempts, 1, 2, 5 ...), one colour per count; the methods that
 * do not execute (attempts 0: nearest neighbour, the open-loop Jacobian, damped least squares, the
 * learners) are markers at x = 0 in the same colours, one marker shape per method, each method a
 * group of its own so that no two markers share a place. Points are the mean over the episodes
 * with error bars of one sample standard deviation (cut at 0 and 100 %). Drawn from the rows whose
 * {@code solved_1mm} was measured (a robot's chain; the arms in length units leave it empty).
 */
final class SolvedFigure {

    /** The file name. */
    static final String FILE = "solved.png";
    /** Picture width in pixels. */
    static final int WIDTH = 900;
    /** Picture height in pixels. */
    static final int HEIGHT = 600;

    /** Room above 100 % and below 0 % so that markers there are drawn whole. */
    private static final double Y_MARGIN = 3;
    private static final Paint LEGEND_GREY = Color.DARK_GRAY;

    private SolvedFigure() {
    }

    /**
     * @param rows a comparison's rows
     * @return whether they call for the figure: some rows hold a measured share of goals solved
     *     within 1 mm, all of one chain (one joint count)
     */
    static boolean applies(List<ComparisonRow> rows) {
        List<ComparisonRow> measured = ComparisonRow.measured(rows);
        return !measured.isEmpty() && ComparisonRow.joints(measured).size() == 1;
    }

    /**
     * One drawn point.
     *
     * @param attempts the executions per goal, 0 for a method that does not execute
     * @param x where it is drawn: k, or a place near 0 for a method that does not execute
     * @param percent the mean and standard deviation of the episodes' shares solved, in %
     */
    record Point(int attempts, double x, Spread percent) {
    }

    /**
     * One series: a method at one learning-situation count.
     *
     * @param method the method's code name
     * @param train the learning situations
     * @param points its points, by attempts
     */
    record Series(String method, double train, List<Point> points) {

        /** @return whether it is drawn as a line: it has no point at 0 (a method that executes) */
        boolean line() {
            return points.stream().noneMatch(p -> p.attempts() == 0);
        }
    }

    /** A series' rows, before they are placed. */

    /**
     * {@return the series drawn, methods in the figures' order, then by learning situations}
     *
     * @param rows a comparison's rows
     * @throws IllegalArgumentException if they do not {@linkplain #applies apply}
     */
    static List<Series> series(List<ComparisonRow> rows) {
        List<ComparisonRow> measured = ComparisonRow.measured(rows);
        if (!applies(rows)) {
            throw new IllegalArgumentException("the solved figure needs rows with a measured solved_1mm, all of one"
                    + " joint count (a robot's chain), got " + measured.size() + " such rows of joints "
                    + ComparisonRow.joints(measured));
        }
        ExecutionPoints grouped = ExecutionPoints.of(measured, ComparisonRow::train, r -> 100 * r.solved1mm());
        List<Series> series = new ArrayList<>();
        for (ExecutionPoints.Line line : grouped.lines()) {
            List<Point> points = new ArrayList<>();
            for (Map.Entry<Integer, List<Double>> p : line.byAttempts().entrySet()) {
                points.add(new Point(p.getKey(), grouped.x(line, p.getKey()), Spread.of(p.getValue())));
            }
            series.add(new Series(line.method(), line.group(), List.copyOf(points)));
        }
        return List.copyOf(series);
    }

    /**
     * @param rows a comparison's rows
     * @param protocol what the subtitle says of the robot and the goals
     * @return the figure
     * @throws IllegalArgumentException if the rows do not {@linkplain #applies apply}
     */
    static JFreeChart chart(List<ComparisonRow> rows, ComparisonProtocol protocol) {
        PngFiles.headless();
        List<Series> series = series(rows);
        List<ComparisonRow> measured = ComparisonRow.measured(rows);
        List<String> methods = ExecutionPoints.methodOrder(measured);
        List<Double> trains = ComparisonRow.trains(measured);
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        double lowestX = Double.POSITIVE_INFINITY;
        int fewest = Integer.MAX_VALUE;
        int most = 0;
        boolean openLoop = false;
        for (Series s : series) {
            YIntervalSeries drawn = new YIntervalSeries(s.method() + "/" + Columns.number(s.train()), false, true);
            for (Point p : s.points()) {
                double mean = p.percent().mean();
                drawn.add(p.x(), mean, Math.max(0, mean - p.percent().std()), Math.min(100, mean + p.percent().std()));
                lowestX = Math.min(lowestX, p.x());
                fewest = Math.min(fewest, p.percent().count());
                most = Math.max(most, p.percent().count());
                openLoop |= p.attempts() == 0;
            }
            data.addSeries(drawn);
        }
        List<Double> ticks = new ArrayList<>();
        if (openLoop) {
            ticks.add(series.stream().flatMap(s -> s.points().stream()).filter(p -> p.attempts() == 0)
                    .mapToDouble(Point::x).average().orElse(0));
        }
        ComparisonRow.attemptCounts(measured).forEach(k -> ticks.add((double) k));
        String protocolText = protocol.describe(0);
        String subtitle = (protocolText.isEmpty() ? "" : protocolText + "; ")
                + ComparisonFigure.episodes(fewest, most)
                + "\nclosed loop: every attempt executed and its landing learnt"
                + (openLoop ? "; markers at 0: the methods that do not execute" : "");
        return Drawing.render(data, series.stream().map(s -> methods.indexOf(s.method())).toList(),
                series.stream().map(s -> trains.indexOf(s.train())).toList(), series.stream().map(Series::line)
                        .toList(), methods, trains, ticks, lowestX, subtitle);
    }

    /** The axes, renderer and legend; the only part that refers to JFreeChart's class hierarchy. */
    private static final class Drawing {

        private Drawing() {
        }

        static JFreeChart render(YIntervalSeriesCollection data, List<Integer> methodOf, List<Integer> trainOf,
                List<Boolean> linesOf, List<String> methods, List<Double> trains, List<Double> ticks, double lowestX,
                String subtitle) {
            double[] tickValues = ticks.stream().mapToDouble(Double::doubleValue).toArray();
            String[] tickLabels = new String[tickValues.length];
            for (int t = 0; t < tickValues.length; t++) {
                tickLabels[t] = t == 0 && tickValues[0] < 1 ? "0" : Columns.number(tickValues[t]);
            }
            NumberAxis xAxis = new ValueTicksAxis("attempts k (executions per goal)", tickValues, tickLabels);
            xAxis.setAutoRange(false);
            xAxis.setRange(ExecutionsAxis.lower(tickValues[0], lowestX),
                    ExecutionsAxis.upper(tickValues[tickValues.length - 1]));
            NumberAxis yAxis = new NumberAxis("goals solved within 1 mm (%)");
            yAxis.setAutoRange(false);
            yAxis.setRange(-Y_MARGIN, 100 + Y_MARGIN);
            yAxis.setTickUnit(new NumberTickUnit(20));
            XYErrorRenderer renderer = ChartStyle.errorBars(6);
            for (int s = 0; s < data.getSeriesCount(); s++) {
                renderer.setSeriesPaint(s, ChartStyle.color(trainOf.get(s)));
                renderer.setSeriesShape(s, ChartStyle.shape(methodOf.get(s)));
                renderer.setSeriesStroke(s, ChartStyle.line());
                renderer.setSeriesLinesVisible(s, linesOf.get(s));
            }
            XYPlot plot = new XYPlot(data, xAxis, yAxis, renderer);
            LegendItemCollection legend = new LegendItemCollection();
            for (int t = 0; t < trains.size(); t++) {
                legend.add(line(Columns.number(trains.get(t)) + " learning situations", ChartStyle.color(t)));
            }
            for (int m = 0; m < methods.size(); m++) {
                legend.add(new LegendItem(ComparisonFigure.label(methods.get(m)), null, null, null,
                        ChartStyle.shape(m), LEGEND_GREY));
            }
            plot.setFixedLegendItems(legend);
            JFreeChart chart = new JFreeChart("Goals solved within 1 mm against attempts", ChartStyle.TITLE, plot,
                    true);
            return ChartStyle.apply(chart, subtitle);
        }

        private static LegendItem line(String label, Paint paint) {
            return new LegendItem(label, null, null, null, false, new Line2D.Double(-7, 0, 7, 0), false, paint, false,
                    paint, ChartStyle.line(), true, new Line2D.Double(-10, 0, 10, 0), ChartStyle.line(), paint);
        }
    }
}
