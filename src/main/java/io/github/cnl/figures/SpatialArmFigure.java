package io.github.cnl.figures;

import io.github.cnl.persist.AtomicFile;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.EpisodeTrace;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.SpatialArm;
import io.github.cnl.tasks.arm.SpatialReach;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import javax.imageio.ImageIO;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.annotations.XYShapeAnnotation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.block.BlockBorder;
import org.jfree.chart.plot.DatasetRenderingOrder;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.title.LegendTitle;
import org.jfree.chart.title.TextTitle;
import org.jfree.chart.ui.Layer;
import org.jfree.chart.ui.Size2D;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * A picture of a learnt spatial arm in its task space, as three projections side by side with
 * equal scales: the top view (x, y), the front view (x, z) and the side view (y, z). Each shows the
 * outline of the reachable volume's projection, the end points of the exploration, every goal as a
 * small cross joined by a thin line to where the answered posture put the end effector (the
 * length of the line is the goal error), and a few answered postures drawn as the polyline of
 * their joints, each with its goal in the same colour.
 *
 * <p>It takes plain numbers; {@link #of(ArmTask, EpisodeTrace, int, String)} fills it from an
 * episode of the spatial arm task:
 * <pre>{@code
 * EpisodeTrace trace = new Episode(config, ArmTask.spatial(6), Protocol.paper(), 1).trace();
 * SpatialArmFigure.of(task, trace, 6, "k_N = 0").build().write(Path.of("spatial-arm.png"));
 * }</pre>
 */
public final class SpatialArmFigure {

    /** Default side of each of the three square panels, in pixels. */
    public static final int DEFAULT_PANEL = 600;

    private static final int HEADER = 78;
    private static final int FOOTER = 44;
    private static final Color POINT = new Color(0x55, 0x55, 0x55, 90);
    private static final Color ERROR = new Color(0xB0, 0x30, 0x30, 170);
    private static final Color OUTLINE = new Color(0x88, 0x88, 0x88);
    private static final BasicStroke DASHED = new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER,
            10f, new float[] {6f, 4f}, 0f);

    /** A projection: which coordinates go across and up. */
    private enum View {
        TOP("top view, from +z", 0, 1),
        FRONT("front view, from −y", 0, 2),
        SIDE("side view, from +x", 1, 2);

        private static final String[] AXES = {"x", "y", "z"};

        final String caption;
        final int across;
        final int up;

        View(String caption, int across, int up) {
            this.caption = caption;
            this.across = across;
            this.up = up;
        }

        String label(int axis) {
            return AXES[axis] + " (length units)";
        }
    }

    private record Goal(double[] goal, double[] reached) {
    }

    private record Posture(double[] goal, double[][] joints) {
    }

    private final double reachRadius;
    private final List<double[]> outline;
    private final List<double[]> endPoints;
    private final List<Goal> goals;
    private final List<Posture> postures;
    private final String title;
    private final String subtitle;
    private final int panel;

    private SpatialArmFigure(Builder b) {
        reachRadius = b.reachRadius;
        outline = List.copyOf(b.outline);
        endPoints = List.copyOf(b.endPoints);
        goals = List.copyOf(b.goals);
        postures = List.copyOf(b.postures);
        title = b.title;
        subtitle = b.subtitle;
        panel = b.panel;
    }

    /**
     * {@return a builder with nothing drawn yet}
     *
     * @param reachRadius the arm's stretched length L, finite and &gt; 0 (the top view's outline)
     */
    public static Builder builder(double reachRadius) {
        return new Builder(reachRadius);
    }

    /**
     * A builder filled from an episode of a spatial arm task: the outline of its reachable
     * volume, the end points of the exploration, every goal with where the answer put the end
     * effector, the first {@code postures} answered postures, a title naming the arm and a subtitle
     * with the mean goal error.
     *
     * @param task the spatial arm task of the episode
     * @param trace the episode in detail ({@link io.github.cnl.tasks.Episode#trace()})
     * @param postures how many answered postures to draw, in [0, 12]
     * @param settings a few words on the learner's settings for the subtitle (say "k_N = 0"), or ""
     * @return the builder
     * @throws IllegalArgumentException if the task is not a spatial arm or {@code postures} is out of range
     */
    public static Builder of(ArmTask task, EpisodeTrace trace, int postures, String settings) {
        Objects.requireNonNull(task, "task");
        Objects.requireNonNull(trace, "trace");
        Objects.requireNonNull(settings, "settings");
        if (!(task.arm() instanceof SpatialArm arm)) {
            throw new IllegalArgumentException("task must be a spatial arm task, got " + task.description());
        }
        if (postures < 0 || postures > 12) {
            throw new IllegalArgumentException("postures must be in [0, 12], got " + postures);
        }
        SpatialReach reach = (SpatialReach) task.reach();
        Builder b = builder(arm.totalLength());
        List<double[]> outline = new ArrayList<>();
        int steps = 240;
        for (int i = 0; i <= steps; i++) {
            double z = reach.maxHeight() * (2.0 * i / steps - 1);
            outline.add(new double[] {reach.maxDistanceFromAxis(z), z});
        }
        b.outline(outline);
        List<double[]> ends = new ArrayList<>();
        for (double[] sample : trace.samples()) {
            ends.add(arm.position(sample));
        }
        b.trainingEndPoints(ends);
        List<double[]> goals = trace.goals();
        List<Answer> answers = trace.answers();
        for (int g = 0; g < goals.size(); g++) {
            double[] posture = task.posture(answers.get(g));
            b.goal(goals.get(g), arm.position(posture));
            if (g < postures) {
                b.posture(goals.get(g), arm.jointPositions(posture));
            }
        }
        b.title(String.format(Locale.ROOT, "A learnt 3-D arm of %d joints: goals and the postures reached",
                arm.joints()));
        String prefix = settings.isBlank() ? "" : settings + ", ";
        b.subtitle(String.format(Locale.ROOT, "%s%d learning situations; mean goal error %.2f %% of the reach"
                + " diameter 2L = %s", prefix, trace.samples().size(), 100 * trace.outcome().meanError(),
                number(2 * arm.totalLength())));
        return b;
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
        BufferedImage image = image();
        Path target = png.toAbsolutePath();
        Files.createDirectories(target.getParent());
        AtomicFile.write(target, out -> ImageIO.write(image, "png", out));
        return png;
    }

    /** {@return the picture: a header, three square panels, a legend} */
    BufferedImage image() {
        PngFiles.headless();
        int width = 3 * panel;
        int height = HEADER + panel + FOOTER;
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            header(g, width);
            View[] views = View.values();
            for (int v = 0; v < views.length; v++) {
                JFreeChart chart = chart(views[v]);
                EqualAspect.apply(chart, panel, panel);
                chart.draw(g, new Rectangle2D.Double(v * panel, HEADER, panel, panel));
            }
            legend(g, width, HEADER + panel);
        } finally {
            g.dispose();
        }
        return image;
    }

    private void header(Graphics2D g, int width) {
        g.setColor(Color.BLACK);
        g.setFont(ChartStyle.TITLE);
        centred(g, title, width, 32);
        if (subtitle != null) {
            g.setColor(Color.DARK_GRAY);
            g.setFont(ChartStyle.SUBTITLE);
            centred(g, subtitle, width, 58);
        }
    }

    private static void centred(Graphics2D g, String text, int width, int baseline) {
        FontMetrics m = g.getFontMetrics();
        g.drawString(text, Math.max(4, (width - m.stringWidth(text)) / 2), baseline);
    }

    private void legend(Graphics2D g, int width, int top) {
        LegendItemCollection items = new LegendItemCollection();
        items.add(new LegendItem("reachable volume (outline of its projection)", null, null, null, false,
                new Rectangle2D.Double(), false, OUTLINE, false, OUTLINE, new BasicStroke(1f), true,
                new Line2D.Double(-9, 0, 9, 0), DASHED, OUTLINE));
        if (!endPoints.isEmpty()) {
            items.add(new LegendItem("exploration end points (" + endPoints.size() + ")", null, null, null,
                    new Ellipse2D.Double(-3, -3, 6, 6), POINT));
        }
        if (!goals.isEmpty()) {
            items.add(new LegendItem("goals (" + goals.size() + ") and the error to the point reached", null, null, null,
                    true, ChartStyle.cross(5), false, ERROR, true, ERROR, new BasicStroke(1.5f), true,
                    new Line2D.Double(-9, 0, 9, 0), new BasicStroke(1.2f), ERROR));
        }
        if (!postures.isEmpty()) {
            Color ink = (Color) ChartStyle.color(0);
            items.add(new LegendItem("postures reached (joints), with their goal", null, null, null, false,
                    new Ellipse2D.Double(-3, -3, 6, 6), true, ink, false, ink, new BasicStroke(1f), true,
                    new Line2D.Double(-9, 0, 9, 0), new BasicStroke(2.5f), ink));
        }
        LegendTitle legend = new LegendTitle(() -> items);
        legend.setItemFont(ChartStyle.TICK);
        legend.setBackgroundPaint(Color.WHITE);
        legend.setFrame(BlockBorder.NONE);
        Size2D size = legend.arrange(g);
        double w = Math.min(size.getWidth(), width);
        legend.draw(g, new Rectangle2D.Double((width - w) / 2, top + (FOOTER - size.getHeight()) / 2, w,
                size.getHeight()));
    }

    private JFreeChart chart(View view) {
        XYSeriesCollection postureData = new XYSeriesCollection();
        XYSeriesCollection targetData = new XYSeriesCollection();
        for (int p = 0; p < postures.size(); p++) {
            Posture posture = postures.get(p);
            XYSeries line = new XYSeries("posture " + p, false, true);
            for (double[] joint : posture.joints()) {
                line.add(joint[view.across], joint[view.up]);
            }
            postureData.addSeries(line);
            XYSeries target = new XYSeries("goal " + p, false, true);
            target.add(posture.goal()[view.across], posture.goal()[view.up]);
            targetData.addSeries(target);
        }
        XYSeriesCollection errorData = new XYSeriesCollection();
        XYSeries errors = new XYSeries("errors", false, true);
        XYSeries crosses = new XYSeries("goals", false, true);
        for (Goal goal : goals) {
            errors.add(goal.goal()[view.across], goal.goal()[view.up]);
            errors.add(goal.reached()[view.across], goal.reached()[view.up]);
            errors.add(goal.reached()[view.across], Double.NaN);
            crosses.add(goal.goal()[view.across], goal.goal()[view.up]);
        }
        errorData.addSeries(errors);
        errorData.addSeries(crosses);
        XYSeriesCollection pointData = new XYSeriesCollection();
        XYSeries points = new XYSeries("end points", false, true);
        endPoints.forEach(p -> points.add(p[view.across], p[view.up]));
        pointData.addSeries(points);

        double extent = 1.06 * reachRadius;
        NumberAxis across = new NumberAxis(view.label(view.across));
        NumberAxis up = new NumberAxis(view.label(view.up));
        across.setRange(-extent, extent);
        up.setRange(-extent, extent);
        NumberTickUnit unit = new NumberTickUnit(tickStep(reachRadius));
        across.setTickUnit(unit);
        up.setTickUnit(unit);

        XYPlot plot = new XYPlot();
        plot.setDomainAxis(across);
        plot.setRangeAxis(up);
        plot.setDatasetRenderingOrder(DatasetRenderingOrder.REVERSE);
        plot.setDataset(0, targetData);
        plot.setRenderer(0, ChartStyle.crosses(postures.size()));
        plot.setDataset(1, postureData);
        plot.setRenderer(1, ChartStyle.postures(postures.size()));
        plot.setDataset(2, errorData);
        plot.setRenderer(2, errorRenderer());
        plot.setDataset(3, pointData);
        XYLineAndShapeRenderer pointRenderer = pointRenderer();
        plot.setRenderer(3, pointRenderer);
        pointRenderer.addAnnotation(new XYShapeAnnotation(outline(view), DASHED, OUTLINE), Layer.BACKGROUND);

        JFreeChart chart = new JFreeChart(null, ChartStyle.TITLE, plot, false);
        ChartStyle.apply(chart, null);
        chart.addSubtitle(new TextTitle(view.caption, ChartStyle.AXIS_LABEL));
        return chart;
    }

    private Shape outline(View view) {
        if (view == View.TOP || outline.isEmpty()) {
            double r = reachRadius;
            return new Ellipse2D.Double(-r, -r, 2 * r, 2 * r);
        }
        Path2D.Double path = new Path2D.Double();
        double[] first = outline.get(0);
        path.moveTo(first[0], first[1]);
        for (int i = 1; i < outline.size(); i++) {
            path.lineTo(outline.get(i)[0], outline.get(i)[1]);
        }
        for (int i = outline.size() - 1; i >= 0; i--) {
            path.lineTo(-outline.get(i)[0], outline.get(i)[1]);
        }
        path.closePath();
        return path;
    }

    private static XYLineAndShapeRenderer errorRenderer() {
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer();
        r.setSeriesLinesVisible(0, true);
        r.setSeriesShapesVisible(0, false);
        r.setSeriesPaint(0, ERROR);
        r.setSeriesStroke(0, new BasicStroke(1.2f));
        r.setSeriesLinesVisible(1, false);
        r.setSeriesShapesVisible(1, true);
        r.setSeriesShapesFilled(1, false);
        r.setSeriesShape(1, ChartStyle.cross(3));
        r.setUseOutlinePaint(true);
        r.setDrawOutlines(true);
        r.setSeriesPaint(1, ERROR);
        r.setSeriesOutlinePaint(1, ERROR);
        r.setSeriesOutlineStroke(1, new BasicStroke(1.2f));
        return r;
    }

    private static XYLineAndShapeRenderer pointRenderer() {
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(false, true);
        r.setSeriesShape(0, new Ellipse2D.Double(-1.5, -1.5, 3, 3));
        r.setSeriesPaint(0, POINT);
        return r;
    }

    /** {@return the smallest of 1, 2, 5 times a power of ten that is at least L / 5} */
    private static double tickStep(double length) {
        double target = length / 5;
        double power = Math.pow(10, Math.floor(Math.log10(target)));
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * power >= target * (1 - 1e-9)) {
                return m * power;
            }
        }
        return 10 * power;
    }

    private static String number(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    /** Builds a {@link SpatialArmFigure}; every method checks its arguments at once and copies arrays. */
    public static final class Builder {

        private final double reachRadius;
        private final List<double[]> outline = new ArrayList<>();
        private final List<double[]> endPoints = new ArrayList<>();
        private final List<Goal> goals = new ArrayList<>();
        private final List<Posture> postures = new ArrayList<>();
        private String title = "A learnt 3-D arm in its task space";
        private String subtitle;
        private int panel = DEFAULT_PANEL;

        private Builder(double reachRadius) {
            this.reachRadius = FigureArguments.positive(reachRadius, "reachRadius");
        }

        /**
         * {@return this builder}
         *
         * @param rhoZ the outline of the reachable volume's projection on a vertical plane: its
         *     largest distance from the vertical axis ρ at heights z, as {ρ, z} from the lowest to
         *     the highest (mirrored about the axis when drawn); without it the side views show the
         *     circle of radius L
         */
        public Builder outline(List<double[]> rhoZ) {
            Objects.requireNonNull(rhoZ, "rhoZ");
            List<double[]> copy = new ArrayList<>();
            for (int i = 0; i < rhoZ.size(); i++) {
                double[] p = rhoZ.get(i);
                if (p == null || p.length != 2 || !Double.isFinite(p[0]) || !Double.isFinite(p[1]) || p[0] < 0) {
                    throw new IllegalArgumentException("outline point " + i + " must be {rho >= 0, z}, finite, got "
                            + Arrays.toString(p));
                }
                copy.add(p.clone());
            }
            outline.clear();
            outline.addAll(copy);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param points end-effector positions of the exploration postures, each {x, y, z} (finite)
         */
        public Builder trainingEndPoints(List<double[]> points) {
            FigureArguments.addPoints(points, 3, "training end point", endPoints);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param goal a goal {x, y, z}
         * @param reached where the answered posture put the end effector, {x, y, z}
         */
        public Builder goal(double[] goal, double[] reached) {
            double[] g = FigureArguments.point(goal, 3, "goal");
            double[] r = FigureArguments.point(reached, 3, "reached");
            goals.add(new Goal(g, r));
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param goal the goal {x, y, z} the posture answered
         * @param joints the posture's joint positions {x, y, z}, base first, end effector last (at least 2)
         */
        public Builder posture(double[] goal, double[][] joints) {
            double[] g = FigureArguments.point(goal, 3, "goal");
            Objects.requireNonNull(joints, "joints");
            if (joints.length < 2) {
                throw new IllegalArgumentException("joints must hold >= 2 points (base to end effector), got "
                        + joints.length);
            }
            double[][] copy = new double[joints.length][];
            for (int j = 0; j < joints.length; j++) {
                copy[j] = FigureArguments.point(joints[j], 3, "joint " + j + " of posture " + postures.size());
            }
            postures.add(new Posture(g, copy));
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
         * @param pixels the side of each of the three square panels, in [300, 2000]
         */
        public Builder panelSize(int pixels) {
            if (pixels < 300 || pixels > 2000) {
                throw new IllegalArgumentException("panel size must be in [300, 2000] pixels, got " + pixels);
            }
            panel = pixels;
            return this;
        }

        /** {@return the figure} */
        public SpatialArmFigure build() {
            return new SpatialArmFigure(this);
        }
    }
}
