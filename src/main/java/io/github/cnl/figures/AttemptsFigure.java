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
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * A comparison's {@code attempts.png}: the mean goal error (% of the reach diameter) against the
 * number of attempts k of the methods that execute (the closed loop, x = 1, 2, 3, 5), one colour
 * per number of joints, with the methods that do not execute drawn as markers at x = 0 in the same
 * colours, one marker shape per method. Drawn at one learning-situation count
 * ({@link ComparisonRow#shownTrain}); the y axis is logarithmic when the means span a decade
 * ({@link ErrorScale}), a mean below its floor drawn at the floor over an arrow. Points of different
 * arms are shifted a little sideways so that their error bars do not hide each other; at 0 each
 * method has its own group of markers, one per arm, so that no two markers share a place.
 */
final class AttemptsFigure {

    /** The file name. */
    static final String FILE = "attempts.png";
    /** Picture width in pixels. */
    static final int WIDTH = 900;
    /** Picture height in pixels. */
    static final int HEIGHT = 600;

    private static final Paint LEGEND_GREY = Color.DARK_GRAY;

    private AttemptsFigure() {
    }

    /**
     * @param rows a comparison's rows at one learning-situation count
     * @return whether they call for the figure: rows of methods that execute at two or more
     *     attempt counts
     */
    static boolean applies(List<ComparisonRow> rows) {
        return ComparisonRow.attemptCounts(rows).size() >= 2;
    }

    /** The values of one marker series: a method at one number of joints, by attempts. */

    /**
     * @param all a comparison's rows
     * @param protocol what the subtitle says of the task and goals
     * @return the figure
     * @throws IllegalArgumentException if the rows at the shown learning situations do not
     *     {@linkplain #applies apply}
     */
    static JFreeChart chart(List<ComparisonRow> all, ComparisonProtocol protocol) {
        PngFiles.headless();
        double train = ComparisonRow.shownTrain(all);
        List<ComparisonRow> rows = ComparisonRow.at(all, train);
        if (!applies(rows)) {
            throw new IllegalArgumentException("the attempts figure needs rows of two or more attempt counts k >= 1,"
                    + " got " + ComparisonRow.attemptCounts(rows));
        }
        ExecutionPoints grouped = ExecutionPoints.of(rows, ComparisonRow::joints, ComparisonRow::errorPercent);
        List<Double> joints = grouped.groups();
        List<String> methods = grouped.methods();
        List<ExecutionPoints.Line> lines = grouped.lines();
        List<Double> means = new ArrayList<>();
        lines.forEach(l -> l.byAttempts().values().forEach(v -> means.add(Spread.of(v).mean())));
        ErrorScale scale = ErrorScale.fit(means);
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        double zeroCentre = grouped.layout().zeroCentre();
        double lowestX = Double.POSITIVE_INFINITY;
        int fewest = Integer.MAX_VALUE;
        int most = 0;
        boolean openLoop = false;
        for (ExecutionPoints.Line line : lines) {
            String name = line.method() + "/" + Columns.number(line.group());
            YIntervalSeries series = new YIntervalSeries(name, false, true);
            for (Map.Entry<Integer, List<Double>> p : line.byAttempts().entrySet()) {
                Spread spread = Spread.of(p.getValue());
                double x = grouped.x(line, p.getKey());
                scale.add(series, x, spread);
                lowestX = Math.min(lowestX, x);
                fewest = Math.min(fewest, spread.count());
                most = Math.max(most, spread.count());
                openLoop |= p.getKey() == 0;
            }
            data.addSeries(series);
        }
        List<Integer> counts = ComparisonRow.attemptCounts(rows);
        List<Double> ticks = new ArrayList<>();
        if (openLoop) {
            ticks.add(zeroCentre);
        }
        counts.forEach(k -> ticks.add((double) k));
        String protocolText = protocol.describe(train);
        String subtitle = (protocolText.isEmpty() ? "" : protocolText + "; ")
                + ComparisonFigure.episodes(fewest, most)
                + "\nclosed loop: every attempt executed and its landing learnt"
                + (openLoop ? "; markers at 0: the methods that do not execute" : "");
        return Drawing.render(data, lines.stream().map(l -> methods.indexOf(l.method())).toList(),
                lines.stream().map(l -> joints.indexOf(l.group())).toList(), lines.stream().map(l -> !l.byAttempts()
                        .containsKey(0)).toList(), methods, joints, ticks, lowestX, scale, subtitle);
    }

    /** The axes, renderer and legend; the only part that refers to JFreeChart's class hierarchy. */
    private static final class Drawing {

        private Drawing() {
        }

        static JFreeChart render(YIntervalSeriesCollection data, List<Integer> methodOf, List<Integer> jointsOf,
                List<Boolean> linesOf, List<String> methods, List<Double> joints, List<Double> ticks, double lowestX,
                ErrorScale scale, String subtitle) {
            double[] tickValues = ticks.stream().mapToDouble(Double::doubleValue).toArray();
            String[] tickLabels = new String[tickValues.length];
            for (int t = 0; t < tickValues.length; t++) {
                tickLabels[t] = t == 0 && tickValues[0] < 1 ? "0" : Columns.number(tickValues[t]);
            }
            NumberAxis xAxis = new ValueTicksAxis("attempts k (executions per goal)", tickValues, tickLabels);
            xAxis.setAutoRange(false);
            xAxis.setRange(ExecutionsAxis.lower(tickValues[0], lowestX),
                    ExecutionsAxis.upper(tickValues[tickValues.length - 1]));
            NumberAxis yAxis = scale.axis();
            yAxis.setLowerMargin(0.06);
            yAxis.setUpperMargin(0.06);
            XYErrorRenderer renderer = scale.renderer(data, 6);
            for (int s = 0; s < data.getSeriesCount(); s++) {
                renderer.setSeriesPaint(s, ChartStyle.color(jointsOf.get(s)));
                renderer.setSeriesShape(s, ChartStyle.shape(methodOf.get(s)));
                renderer.setSeriesStroke(s, ChartStyle.line());
                renderer.setSeriesLinesVisible(s, linesOf.get(s));
            }
            XYPlot plot = new XYPlot(data, xAxis, yAxis, renderer);
            LegendItemCollection legend = new LegendItemCollection();
            for (int j = 0; j < joints.size(); j++) {
                legend.add(line(Columns.describe("joints", joints.get(j)), ChartStyle.color(j)));
            }
            for (int m = 0; m < methods.size(); m++) {
                legend.add(new LegendItem(ComparisonFigure.label(methods.get(m)), null, null, null,
                        ChartStyle.shape(m), LEGEND_GREY));
            }
            if (scale.anyAtFloor()) {
                legend.add(ErrorScale.floorLegend());
            }
            plot.setFixedLegendItems(legend);
            JFreeChart chart = new JFreeChart("Goal error against attempts", ChartStyle.TITLE, plot, true);
            return ChartStyle.apply(chart, subtitle);
        }

        private static LegendItem line(String label, Paint paint) {
            return new LegendItem(label, null, null, null, false, new Line2D.Double(-7, 0, 7, 0), false, paint, false,
                    paint, ChartStyle.line(), true, new Line2D.Double(-10, 0, 10, 0), ChartStyle.line(), paint);
        }
    }
}
