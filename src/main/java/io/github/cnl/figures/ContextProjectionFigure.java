package io.github.cnl.figures;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import java.awt.BasicStroke;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Objects;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.annotations.XYShapeAnnotation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.Layer;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The validity ranges of a learner's contexts projected onto two perceptions (the paper's Figures 1
 * and 2): each context is the box of its ranges on those perceptions, filled with a transparent
 * colour for its confidence (darker is more confident; a colour scale on the right), least confident
 * drawn first.
 */
public final class ContextProjectionFigure {

    /** Picture width in pixels. */
    public static final int WIDTH = 900;
    /** Picture height in pixels. */
    public static final int HEIGHT = 760;

    private static final int FILL_ALPHA = 70;
    private static final int LINE_ALPHA = 200;

    private ContextProjectionFigure() {
    }

    /**
     * Writes the projection with a default title and the axis labels "perception i".
     *
     * @param snapshot a learner's snapshot with at least one context
     * @param perceptionX the perception on the x axis, in [0, dimension)
     * @param perceptionY the perception on the y axis, in [0, dimension), not {@code perceptionX}
     * @param png the PNG file (parent folders are created; an existing file is replaced)
     * @return {@code png}
     * @throws IllegalArgumentException if the snapshot has no context or an index is out of range
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     * @throws IOException if writing fails
     */
    public static Path write(LearnerSnapshot snapshot, int perceptionX, int perceptionY, Path png) throws IOException {
        return write(snapshot, perceptionX, perceptionY, png, null, null, null);
    }

    /**
     * Writes the projection.
     *
     * @param snapshot a learner's snapshot with at least one context
     * @param perceptionX the perception on the x axis, in [0, dimension)
     * @param perceptionY the perception on the y axis, in [0, dimension), not {@code perceptionX}
     * @param png the PNG file (parent folders are created; an existing file is replaced)
     * @param title the title, or null for "Validity ranges of N contexts"
     * @param xLabel the x axis label, or null for "perception " + perceptionX
     * @param yLabel the y axis label, or null for "perception " + perceptionY
     * @return {@code png}
     * @throws IllegalArgumentException if the snapshot has no context or an index is out of range
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     * @throws IOException if writing fails
     */
    public static Path write(LearnerSnapshot snapshot, int perceptionX, int perceptionY, Path png, String title,
            String xLabel, String yLabel) throws IOException {
        return write(snapshot, perceptionX, perceptionY, png, title, xLabel, yLabel, null);
    }

    /**
     * Writes the projection with a colour scale spanning at least the given confidences, so that
     * several projections share one scale.
     *
     * @param snapshot a learner's snapshot with at least one context
     * @param perceptionX the perception on the x axis, in [0, dimension)
     * @param perceptionY the perception on the y axis, in [0, dimension), not {@code perceptionX}
     * @param png the PNG file (parent folders are created; an existing file is replaced)
     * @param title the title, or null for "Validity ranges of N contexts"
     * @param xLabel the x axis label, or null for "perception " + perceptionX
     * @param yLabel the y axis label, or null for "perception " + perceptionY
     * @param range the confidences the scale spans at least, or null for the contexts' own
     * @return {@code png}
     * @throws IllegalArgumentException if the snapshot has no context or an index is out of range
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     * @throws IOException if writing fails
     */
    public static Path write(LearnerSnapshot snapshot, int perceptionX, int perceptionY, Path png, String title,
            String xLabel, String yLabel, ConfidenceRange range) throws IOException {
        JFreeChartCheck.require();
        Objects.requireNonNull(png, "png");
        return PngFiles.save(chart(snapshot, perceptionX, perceptionY, title, xLabel, yLabel, range), WIDTH, HEIGHT,
                png);
    }

    /**
     * @return the chart of {@link #write(LearnerSnapshot, int, int, Path, String, String, String)}
     */
    static JFreeChart chart(LearnerSnapshot snapshot, int px, int py, String title, String xLabel, String yLabel) {
        return chart(snapshot, px, py, title, xLabel, yLabel, null);
    }

    /**
     * The chart of {@link #write(LearnerSnapshot, int, int, Path, String, String, String, ConfidenceRange)}.
     *
     * @param snapshot a learner's snapshot with at least one context
     * @param px the perception on the x axis
     * @param py the perception on the y axis
     * @param title the title, or null
     * @param xLabel the x axis label, or null
     * @param yLabel the y axis label, or null
     * @param range the confidences the scale spans at least, or null for the contexts' own
     * @return the chart
     */
    static JFreeChart chart(LearnerSnapshot snapshot, int px, int py, String title, String xLabel, String yLabel,
            ConfidenceRange range) {
        return Drawing.chart(snapshot, px, py, title, xLabel, yLabel, range);
    }

    /**
     * The projection drawn with JFreeChart. Only this nested class refers to JFreeChart's class hierarchy, so the enclosing class
     * loads without JFreeChart and its entry points can say what is missing ({@link JFreeChartCheck}).
     */
    private static final class Drawing {

        private Drawing() {
        }

        static JFreeChart chart(LearnerSnapshot snapshot, int px, int py, String title, String xLabel, String yLabel,
                ConfidenceRange range) {
            Objects.requireNonNull(snapshot, "snapshot");
            List<ContextSnapshot> contexts = snapshot.contexts();
            if (contexts.isEmpty()) {
                throw new IllegalArgumentException("snapshot must hold at least one context, got none");
            }
            int dimension = contexts.get(0).dimension();
            checkIndex("perceptionX", px, dimension);
            checkIndex("perceptionY", py, dimension);
            if (px == py) {
                throw new IllegalArgumentException("perceptionY must differ from perceptionX, both are " + px);
            }
            PngFiles.headless();
            double[] bounds = {Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY,
                Double.NEGATIVE_INFINITY};
            int lo = Integer.MAX_VALUE;
            int hi = Integer.MIN_VALUE;
            for (ContextSnapshot c : contexts) {
                if (c.dimension() != dimension) {
                    throw new IllegalArgumentException("every context must have " + dimension
                            + " perceptions, context " + c.id() + " has " + c.dimension());
                }
                bounds[0] = Math.min(bounds[0], c.start(px));
                bounds[1] = Math.max(bounds[1], c.end(px));
                bounds[2] = Math.min(bounds[2], c.start(py));
                bounds[3] = Math.max(bounds[3], c.end(py));
                lo = Math.min(lo, c.confidence());
                hi = Math.max(hi, c.confidence());
            }
            for (double b : bounds) {
                if (!Double.isFinite(b)) {
                    throw new IllegalArgumentException("validity ranges on perceptions " + px + " and " + py
                            + " must be finite to be drawn, got bounds " + java.util.Arrays.toString(bounds));
                }
            }
            if (range != null) {
                lo = Math.min(lo, range.lowest());
                hi = Math.max(hi, range.highest());
            }
            ConfidenceScale scale = new ConfidenceScale(lo, hi);

            NumberAxis xAxis = new NumberAxis(xLabel == null ? "perception " + px : xLabel);
            NumberAxis yAxis = new NumberAxis(yLabel == null ? "perception " + py : yLabel);
            range(xAxis, bounds[0], bounds[1]);
            range(yAxis, bounds[2], bounds[3]);
            XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(false, false);
            List<ContextSnapshot> ordered = new ArrayList<>(contexts);
            ordered.sort(Comparator.comparingInt(ContextSnapshot::confidence));
            BasicStroke stroke = new BasicStroke(1f);
            for (ContextSnapshot c : ordered) {
                Rectangle2D box = new Rectangle2D.Double(c.start(px), c.start(py), c.end(px) - c.start(px),
                        c.end(py) - c.start(py));
                renderer.addAnnotation(new XYShapeAnnotation(box, stroke, scale.color(c.confidence(), LINE_ALPHA),
                        scale.color(c.confidence(), FILL_ALPHA)), Layer.BACKGROUND);
            }
            XYPlot plot = new XYPlot(new XYSeriesCollection(), xAxis, yAxis, renderer);
            String heading = title == null ? "Validity ranges of " + contexts.size()
                    + (contexts.size() == 1 ? " context" : " contexts") : title;
            JFreeChart chart = new JFreeChart(heading, ChartStyle.TITLE, plot, false);
            ChartStyle.apply(chart, "projection on perceptions " + px + " and " + py
                    + "; colour = confidence, on a scale from " + lo + " to " + hi);
            chart.addSubtitle(scale.legend());
            return chart;
        }

        private static void checkIndex(String name, int index, int dimension) {
            if (index < 0 || index >= dimension) {
                throw new IllegalArgumentException(name + " must be in [0, " + (dimension - 1) + "] (the snapshot has "
                        + dimension + " perceptions), got " + index);
            }
        }

        private static void range(NumberAxis axis, double lo, double hi) {
            double span = hi - lo;
            double margin = span > 0 ? 0.04 * span : Math.max(1, Math.abs(lo) * 0.1);
            axis.setRange(lo - margin, hi + margin);
            axis.setAutoRangeIncludesZero(false);
        }
    }
}
