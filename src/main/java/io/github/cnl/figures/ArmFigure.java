package io.github.cnl.figures;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Objects;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.annotations.XYShapeAnnotation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.DatasetRenderingOrder;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.Layer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * A picture of one learnt arm in its task space, with equal scales on x and y: the end points of
 * the exploration postures (the paper's Figure 4), the (x, y) validity ranges of the contexts as
 * transparent boxes coloured by confidence, the boundary of the reachable disk, and a few goals as
 * crosses with the posture the learner reached for each, drawn as the polyline of its joints.
 *
 * <p>It takes plain numbers, so any code that trains a learner on an arm can draw it:
 * <pre>{@code
 * ArmFigure.builder(50)
 *     .trainingEndPoints(points)                  // List<double[]> of {x, y}
 *     .context(new double[] {x0, x1, y0, y1}, confidence)
 *     .goal(new double[] {gx, gy}, xs, ys)        // joint positions, base first
 *     .title("3 joints after 1000 learning cycles")
 *     .build().write(Path.of("arm.png"));
 * }</pre>
 */
public final class ArmFigure {

    /** Default picture side in pixels (the picture is square unless {@link Builder#size} says otherwise). */
    public static final int DEFAULT_SIDE = 800;

    private static final Color POINT = new Color(0x55, 0x55, 0x55, 150);
    private static final Color DISK = new Color(0x88, 0x88, 0x88);
    private static final int BOX_FILL_ALPHA = 40;
    private static final int BOX_LINE_ALPHA = 110;

    private final double reachRadius;
    private final List<double[]> endPoints;
    private final List<Box> contexts;
    private final List<Goal> goals;
    private final String title;
    private final String subtitle;
    private final int width;
    private final int height;
    private final ConfidenceRange confidenceRange;

    private record Box(double x0, double x1, double y0, double y1, int confidence) {
    }

    private record Goal(double x, double y, double[] xs, double[] ys) {
    }

    private ArmFigure(Builder b) {
        reachRadius = b.reachRadius;
        endPoints = List.copyOf(b.endPoints);
        contexts = List.copyOf(b.contexts);
        goals = List.copyOf(b.goals);
        title = b.title;
        subtitle = b.subtitle;
        width = b.width;
        height = b.height;
        confidenceRange = b.confidenceRange;
    }

    /**
     * {@return a builder with nothing drawn yet}
     *
     * @param reachRadius the radius of the reachable disk (the arm's total length), finite and &gt; 0
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     */
    public static Builder builder(double reachRadius) {
        JFreeChartCheck.require();
        return new Builder(reachRadius);
    }

    /**
     * Draws the picture and writes it.
     *
     * @param png the PNG file (parent folders are created; an existing file is replaced)
     * @return {@code png}
     * @throws IOException if writing fails
     */
    public Path write(Path png) throws IOException {
        Objects.requireNonNull(png, "png");
        return PngFiles.save(chart(), width, height, png);
    }

    /** {@return the chart, laid out with equal units per pixel at this figure's size} */
    JFreeChart chart() {
        return new Drawing().chart();
    }

    /**
     * The picture drawn with JFreeChart. Only this nested class refers to JFreeChart's class hierarchy, so the enclosing class
     * loads without JFreeChart and its entry points can say what is missing ({@link JFreeChartCheck}).
     */
    private final class Drawing {

        JFreeChart chart() {
            PngFiles.headless();
            XYSeriesCollection goalData = new XYSeriesCollection();
            XYSeriesCollection postureData = new XYSeriesCollection();
            XYSeriesCollection pointData = new XYSeriesCollection();
            XYSeries points = new XYSeries("training end points", false, true);
            endPoints.forEach(p -> points.add(p[0], p[1]));
            pointData.addSeries(points);
            for (int g = 0; g < goals.size(); g++) {
                Goal goal = goals.get(g);
                XYSeries cross = new XYSeries("goal " + g, false, true);
                cross.add(goal.x(), goal.y());
                goalData.addSeries(cross);
                XYSeries posture = new XYSeries("posture " + g, false, true);
                for (int j = 0; j < goal.xs().length; j++) {
                    posture.add(goal.xs()[j], goal.ys()[j]);
                }
                postureData.addSeries(posture);
            }

            double extent = 1.08 * Math.max(reachRadius, extentOfData());
            NumberAxis xAxis = new NumberAxis("x (length units)");
            NumberAxis yAxis = new NumberAxis("y (length units)");
            xAxis.setRange(-extent, extent);
            yAxis.setRange(-extent, extent);

            XYPlot plot = new XYPlot();
            plot.setDomainAxis(xAxis);
            plot.setRangeAxis(yAxis);
            plot.setDatasetRenderingOrder(DatasetRenderingOrder.REVERSE);
            plot.setDataset(0, goalData);
            plot.setRenderer(0, goalRenderer());
            plot.setDataset(1, postureData);
            plot.setRenderer(1, ChartStyle.postures(goals.size()));
            plot.setDataset(2, pointData);
            XYLineAndShapeRenderer pointRenderer = pointRenderer();
            plot.setRenderer(2, pointRenderer);
            ConfidenceScale scale = contexts.isEmpty() ? null : scale();
            addBackground(pointRenderer, scale);
            plot.setFixedLegendItems(legend(scale));

            JFreeChart chart = new JFreeChart(title, ChartStyle.TITLE, plot, true);
            ChartStyle.apply(chart, subtitle);
            if (scale != null) {
                chart.addSubtitle(scale.legend());
            }
            EqualAspect.apply(chart, width, height);
            return chart;
        }

        private double extentOfData() {
            double m = 0;
            for (double[] p : endPoints) {
                m = Math.max(m, Math.max(Math.abs(p[0]), Math.abs(p[1])));
            }
            for (Goal g : goals) {
                m = Math.max(m, Math.max(Math.abs(g.x()), Math.abs(g.y())));
                for (int j = 0; j < g.xs().length; j++) {
                    m = Math.max(m, Math.max(Math.abs(g.xs()[j]), Math.abs(g.ys()[j])));
                }
            }
            return m;
        }

        private ConfidenceScale scale() {
            int lo = contexts.stream().mapToInt(Box::confidence).min().orElse(0);
            int hi = contexts.stream().mapToInt(Box::confidence).max().orElse(0);
            if (confidenceRange != null) {
                lo = Math.min(lo, confidenceRange.lowest());
                hi = Math.max(hi, confidenceRange.highest());
            }
            return new ConfidenceScale(lo, hi);
        }

        /** The disk and the context boxes, under every data point, least confident first. */
        private void addBackground(XYLineAndShapeRenderer renderer, ConfidenceScale scale) {
            double r = reachRadius;
            renderer.addAnnotation(new XYShapeAnnotation(new Ellipse2D.Double(-r, -r, 2 * r, 2 * r),
                    new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {6f, 4f}, 0f),
                    DISK), Layer.BACKGROUND);
            if (scale == null) {
                return;
            }
            List<Box> ordered = new ArrayList<>(contexts);
            ordered.sort(Comparator.comparingInt(Box::confidence));
            BasicStroke thin = new BasicStroke(0.8f);
            for (Box b : ordered) {
                Rectangle2D rect = new Rectangle2D.Double(b.x0(), b.y0(), b.x1() - b.x0(), b.y1() - b.y0());
                renderer.addAnnotation(new XYShapeAnnotation(rect, thin, scale.color(b.confidence(), BOX_LINE_ALPHA),
                        scale.color(b.confidence(), BOX_FILL_ALPHA)), Layer.BACKGROUND);
            }
        }

        private XYLineAndShapeRenderer goalRenderer() {
            XYLineAndShapeRenderer r = ChartStyle.crosses(goals.size());
            r.setDefaultShape(ChartStyle.cross(7));
            r.setUseFillPaint(true);
            return r;
        }

        private static XYLineAndShapeRenderer pointRenderer() {
            XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(false, true);
            r.setSeriesShape(0, new Ellipse2D.Double(-1.75, -1.75, 3.5, 3.5));
            r.setSeriesPaint(0, POINT);
            return r;
        }

        private LegendItemCollection legend(ConfidenceScale scale) {
            LegendItemCollection items = new LegendItemCollection();
            if (!endPoints.isEmpty()) {
                items.add(new LegendItem("training end points (" + endPoints.size() + ")", null, null, null,
                        new Ellipse2D.Double(-3, -3, 6, 6), POINT));
            }
            if (scale != null) {
                LegendItem box = new LegendItem("context (x, y) ranges (" + contexts.size() + ")", null, null, null,
                        new Rectangle2D.Double(-6, -5, 12, 10), scale.color(scale.getUpperBound() / 2
                        + scale.getLowerBound() / 2, 110));
                items.add(box);
            }
            if (!goals.isEmpty()) {
                Color ink = (Color) ChartStyle.color(0);
                LegendItem goal = new LegendItem("goals", null, null, null, true, ChartStyle.cross(6), false, ink, true,
                        ink, new BasicStroke(2.5f), false, new Line2D.Double(-7, 0, 7, 0), new BasicStroke(1f), ink);
                items.add(goal);
                items.add(new LegendItem("reached postures (joints)", null, null, null, false,
                        new Ellipse2D.Double(-3, -3, 6, 6), true, ink, false, ink, new BasicStroke(1f), true,
                        new Line2D.Double(-9, 0, 9, 0), new BasicStroke(2.5f), ink));
            }
            items.add(new LegendItem("reachable disk", null, null, null, false, new Rectangle2D.Double(), false, DISK,
                    false, DISK, new BasicStroke(1f), true, new Line2D.Double(-9, 0, 9, 0),
                    new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {6f, 4f}, 0f),
                    DISK));
            return items;
        }
    }

    /** Builds an {@link ArmFigure}; every method checks its arguments at once and copies arrays. */
    public static final class Builder {

        private final double reachRadius;
        private final List<double[]> endPoints = new ArrayList<>();
        private final List<Box> contexts = new ArrayList<>();
        private final List<Goal> goals = new ArrayList<>();
        private String title = "Learnt arm in its task space";
        private String subtitle;
        private int width = DEFAULT_SIDE;
        private int height = DEFAULT_SIDE;
        private ConfidenceRange confidenceRange;

        private Builder(double reachRadius) {
            this.reachRadius = FigureArguments.positive(reachRadius, "reachRadius");
        }

        /**
         * {@return this builder}
         *
         * @param points end-effector positions of the exploration postures, each {x, y} (finite)
         */
        public Builder trainingEndPoints(List<double[]> points) {
            FigureArguments.addPoints(points, 2, "training end point", endPoints);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param ranges a context's validity ranges on x and y, {x0, x1, y0, y1} with x0 &lt;= x1, y0 &lt;= y1
         * @param confidence its confidence
         */
        public Builder context(double[] ranges, int confidence) {
            Objects.requireNonNull(ranges, "ranges");
            if (ranges.length != 4) {
                throw new IllegalArgumentException("context ranges must be {x0, x1, y0, y1} (4 numbers), got "
                        + ranges.length);
            }
            for (double v : ranges) {
                if (!Double.isFinite(v)) {
                    throw new IllegalArgumentException("context ranges must be finite, got " + java.util.Arrays.toString(ranges));
                }
            }
            if (ranges[0] > ranges[1] || ranges[2] > ranges[3]) {
                throw new IllegalArgumentException("context ranges must have x0 <= x1 and y0 <= y1, got "
                        + java.util.Arrays.toString(ranges));
            }
            contexts.add(new Box(ranges[0], ranges[1], ranges[2], ranges[3], confidence));
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param ranges contexts' {x0, x1, y0, y1}, as for {@link #context}
         * @param confidences their confidences, one per range
         */
        public Builder contexts(List<double[]> ranges, List<Integer> confidences) {
            Objects.requireNonNull(ranges, "ranges");
            Objects.requireNonNull(confidences, "confidences");
            if (ranges.size() != confidences.size()) {
                throw new IllegalArgumentException("ranges and confidences must have the same size, got "
                        + ranges.size() + " and " + confidences.size());
            }
            for (int i = 0; i < ranges.size(); i++) {
                context(ranges.get(i), confidences.get(i));
            }
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param goal the goal {x, y}
         * @param xs the x of the reached posture's joints, base first, end effector last (at least 2)
         * @param ys their y, as many as xs
         */
        public Builder goal(double[] goal, double[] xs, double[] ys) {
            double[] g = FigureArguments.point(goal, 2, "goal");
            Objects.requireNonNull(xs, "xs");
            Objects.requireNonNull(ys, "ys");
            if (xs.length < 2 || xs.length != ys.length) {
                throw new IllegalArgumentException("xs and ys must have the same length >= 2 (base to end effector), got "
                        + xs.length + " and " + ys.length);
            }
            for (int j = 0; j < xs.length; j++) {
                if (!Double.isFinite(xs[j]) || !Double.isFinite(ys[j])) {
                    throw new IllegalArgumentException("joint " + j + " of the posture for goal " + goals.size()
                            + " must be finite, got (" + xs[j] + ", " + ys[j] + ")");
                }
            }
            goals.add(new Goal(g[0], g[1], xs.clone(), ys.clone()));
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param text the title
         */
        public Builder title(String text) {
            title = Objects.requireNonNull(text, "title");
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param text a line under the title (none by default)
         */
        public Builder subtitle(String text) {
            subtitle = Objects.requireNonNull(text, "subtitle");
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param pixelsWide picture width, in [100, 10000]
         * @param pixelsHigh picture height, in [100, 10000]
         */
        public Builder size(int pixelsWide, int pixelsHigh) {
            PngFiles.checkSize(pixelsWide, pixelsHigh);
            width = pixelsWide;
            height = pixelsHigh;
            return this;
        }

        /**
         * Sets the confidences the colour scale spans at least (by default its contexts' own), so
         * that several pictures share one scale.
         *
         * @param range the confidences to span
         * @return this builder
         */
        public Builder confidenceRange(ConfidenceRange range) {
            confidenceRange = Objects.requireNonNull(range, "range");
            return this;
        }

        /** {@return the figure} */
        public ArmFigure build() {
            return new ArmFigure(this);
        }
    }
}
