package io.github.cnl.figures;

import io.github.cnl.experiment.Axis;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Paint;
import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.block.BlockBorder;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.title.LegendTitle;
import org.jfree.chart.title.TextTitle;
import org.jfree.chart.ui.RectangleInsets;

/** The common look of the figures: white background, large sans-serif fonts, a colour-blind-safe palette. */
final class ChartStyle {

    /** Title font. */
    static final Font TITLE = new Font(Font.SANS_SERIF, Font.BOLD, 20);
    /** Subtitle font. */
    static final Font SUBTITLE = new Font(Font.SANS_SERIF, Font.PLAIN, 14);
    /** Axis label font. */
    static final Font AXIS_LABEL = new Font(Font.SANS_SERIF, Font.PLAIN, 16);
    /** Tick label and legend font. */
    static final Font TICK = new Font(Font.SANS_SERIF, Font.PLAIN, 14);
    /** Light grey of the grid lines. */
    static final Color GRID = new Color(0xDD, 0xDD, 0xDD);

    /** Okabe and Ito's palette, without its yellow, which is hard to see on white. */
    private static final Color[] PALETTE = {
        new Color(0x00, 0x72, 0xB2), new Color(0xD5, 0x5E, 0x00), new Color(0x00, 0x9E, 0x73),
        new Color(0xCC, 0x79, 0xA7), new Color(0xE6, 0x9F, 0x00), new Color(0x56, 0xB4, 0xE9),
        Color.BLACK,
    };

    private ChartStyle() {
    }

    /**
     * @param series a series index, at least 0
     * @return its colour, cycling through the palette
     */
    static Paint color(int series) {
        return PALETTE[series % PALETTE.length];
    }

    /** The number of distinct marker shapes before {@link #shape} cycles: more than the compared methods. */
    static final int SHAPES = 8;

    /**
     * A series' marker: circle, square, triangle, diamond, inverted triangle, star, plus, cross,
     * cycling after {@value #SHAPES}.
     *
     * @param series a series index, at least 0
     * @return its marker shape
     */
    static Shape shape(int series) {
        double s = 9;
        double h = s / 2;
        return switch (series % SHAPES) {
            case 0 -> new Ellipse2D.Double(-h, -h, s, s);
            case 1 -> new Rectangle2D.Double(-h + 0.5, -h + 0.5, s - 1, s - 1);
            case 2 -> polygon(0, -h - 1, h + 1, h, -h - 1, h);
            case 3 -> polygon(0, -h - 1, h + 1, 0, 0, h + 1, -h - 1, 0);
            case 4 -> polygon(0, h + 1, h + 1, -h, -h - 1, -h);
            case 5 -> star(h + 2, h * 0.45);
            case 6 -> plus(h + 0.5, 1.8);
            default -> AffineTransform.getRotateInstance(Math.PI / 4).createTransformedShape(plus(h + 1, 1.8));
        };
    }

    /** A plus of arms {@code arm} long from the centre and {@code half} half wide. */
    private static Shape plus(double arm, double half) {
        return polygon(-half, -arm, half, -arm, half, -half, arm, -half, arm, half, half, half, half, arm, -half, arm,
                -half, half, -arm, half, -arm, -half, -half, -half);
    }

    /**
     * A five-pointed star, its first point up.
     *
     * @param outer the radius of its points
     * @param inner the radius of its notches
     * @return the shape, centred on the origin
     */
    private static Shape star(double outer, double inner) {
        double[] xy = new double[20];
        for (int i = 0; i < 10; i++) {
            double r = i % 2 == 1 ? inner : outer;
            double a = -Math.PI / 2 + Math.PI * i / 5;
            xy[2 * i] = r * Math.cos(a);
            xy[2 * i + 1] = r * Math.sin(a);
        }
        return polygon(xy);
    }

    /**
     * A marker over a downward arrow: a point drawn at the lower end of an axis, its value below it.
     *
     * @param marker the point's marker, centred on the origin
     * @return the marker with a stem and an arrow head under it
     */
    static Shape belowFloor(Shape marker) {
        double bottom = marker.getBounds2D().getMaxY();
        Path2D.Double p = new Path2D.Double(marker);
        p.append(new Rectangle2D.Double(-1, bottom + 1, 2, 5), false);
        p.append(polygon(-4, bottom + 6, 4, bottom + 6, 0, bottom + 11), false);
        return p;
    }

    private static Shape polygon(double... xy) {
        Path2D.Double p = new Path2D.Double();
        p.moveTo(xy[0], xy[1]);
        for (int i = 2; i < xy.length; i += 2) {
            p.lineTo(xy[i], xy[i + 1]);
        }
        p.closePath();
        return p;
    }

    /**
     * @param h half the side of the cross's square, in pixels
     * @return an x-shaped cross centred on the origin, two strokes from corner to corner
     */
    static Shape cross(double h) {
        Path2D.Double p = new Path2D.Double();
        p.moveTo(-h, -h);
        p.lineTo(h, h);
        p.moveTo(-h, h);
        p.lineTo(h, -h);
        return p;
    }

    /**
     * @param seriesCount the number of series drawn
     * @return a renderer of points as {@link #cross crosses} of half side 7 pixels, outlined 3 pixels
     *     wide and not filled, series {@code i} in {@link #color} {@code i}, without lines
     */
    static XYLineAndShapeRenderer crosses(int seriesCount) {
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(false, true);
        r.setDefaultShapesFilled(false);
        r.setUseOutlinePaint(true);
        r.setDrawOutlines(true);
        r.setDefaultOutlineStroke(new BasicStroke(3f));
        for (int i = 0; i < seriesCount; i++) {
            r.setSeriesShape(i, cross(7));
            r.setSeriesPaint(i, color(i));
            r.setSeriesOutlinePaint(i, color(i));
        }
        return r;
    }

    /**
     * @param seriesCount the number of postures drawn, one series each
     * @return a renderer of arm postures: each series a polyline through its joints, drawn 2.5 pixels
     *     wide with round ends and joins, a dot of 6 pixels at each joint, series {@code i} in
     *     {@link #color} {@code i}
     */
    static XYLineAndShapeRenderer postures(int seriesCount) {
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, true);
        Shape joint = new Ellipse2D.Double(-3, -3, 6, 6);
        for (int i = 0; i < seriesCount; i++) {
            r.setSeriesPaint(i, color(i));
            r.setSeriesStroke(i, new BasicStroke(2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            r.setSeriesShape(i, joint);
        }
        return r;
    }

    /** @return the stroke of series lines */
    static BasicStroke line() {
        return new BasicStroke(2f);
    }

    /**
     * Applies the look to a chart with an XY plot.
     *
     * @param chart the chart (modified)
     * @param subtitle a line under the title, or null for none
     * @return {@code chart}
     */
    static JFreeChart apply(JFreeChart chart, String subtitle) {
        chart.setBackgroundPaint(Color.WHITE);
        chart.setAntiAlias(true);
        chart.setTextAntiAlias(true);
        chart.setPadding(new RectangleInsets(8, 8, 8, 16));
        if (chart.getTitle() != null) {
            chart.getTitle().setFont(TITLE);
        }
        if (subtitle != null && !subtitle.isBlank()) {
            TextTitle sub = new TextTitle(subtitle, SUBTITLE);
            sub.setPaint(Color.DARK_GRAY);
            chart.addSubtitle(0, sub);
        }
        LegendTitle legend = chart.getLegend();
        if (legend != null) {
            legend.setItemFont(TICK);
            legend.setBackgroundPaint(Color.WHITE);
            legend.setFrame(BlockBorder.NONE);
        }
        plot(chart.getXYPlot());
        return chart;
    }

    /**
     * @param capLength the length of an error bar's caps, in pixels
     * @return the figures' renderer of means with vertical error bars: lines and markers shown, no
     *     horizontal bars; each figure sets its series' colours and shapes
     */
    static XYErrorRenderer errorBars(double capLength) {
        return errorBars(new XYErrorRenderer(), capLength);
    }

    /**
     * Gives a renderer of means with vertical error bars the figures' look (see {@link #errorBars(double)}).
     *
     * @param renderer the renderer (modified)
     * @param capLength the length of an error bar's caps, in pixels
     * @return {@code renderer}
     */
    static XYErrorRenderer errorBars(XYErrorRenderer renderer, double capLength) {
        renderer.setDrawXError(false);
        renderer.setDefaultLinesVisible(true);
        renderer.setDefaultShapesVisible(true);
        renderer.setCapLength(capLength);
        renderer.setErrorStroke(new BasicStroke(1.2f));
        return renderer;
    }

    /**
     * @param capLength the length of an error bar's caps, in pixels
     * @param seriesCount the number of series drawn
     * @return the renderer of {@link #errorBars(double)}, series {@code i} drawn in {@link #color}
     *     {@code i}, with {@link #shape} {@code i} and the {@link #line} stroke
     */
    static XYErrorRenderer errorBars(double capLength, int seriesCount) {
        XYErrorRenderer renderer = errorBars(capLength);
        for (int i = 0; i < seriesCount; i++) {
            renderer.setSeriesPaint(i, color(i));
            renderer.setSeriesShape(i, shape(i));
            renderer.setSeriesStroke(i, line());
        }
        return renderer;
    }

    /**
     * Gives the axes the same margin at both ends, and no range that sticks to zero.
     *
     * @param margin the margin, a fraction of the axis's range
     * @param axes the axes (modified)
     */
    static void margins(double margin, NumberAxis... axes) {
        for (NumberAxis axis : axes) {
            axis.setAutoRangeStickyZero(false);
            axis.setLowerMargin(margin);
            axis.setUpperMargin(margin);
        }
    }

    /**
     * Applies the look to one XY plot (a whole chart's, or a panel of a combined plot): background,
     * grid and axes; an axis the plot does not have is left alone.
     *
     * @param plot the plot (modified)
     */
    static void plot(XYPlot plot) {
        plot.setBackgroundPaint(Color.WHITE);
        plot.setOutlinePaint(Color.GRAY);
        plot.setDomainGridlinePaint(GRID);
        plot.setRangeGridlinePaint(GRID);
        plot.setDomainGridlineStroke(new BasicStroke(1f));
        plot.setRangeGridlineStroke(new BasicStroke(1f));
        plot.setAxisOffset(RectangleInsets.ZERO_INSETS);
        axis(plot.getDomainAxis());
        axis(plot.getRangeAxis());
    }

    private static void axis(ValueAxis axis) {
        if (axis == null) {
            return;
        }
        axis.setLabelFont(AXIS_LABEL);
        axis.setTickLabelFont(TICK);
        axis.setLabelPaint(Color.BLACK);
        axis.setTickLabelPaint(Color.BLACK);
        axis.setAxisLinePaint(Color.GRAY);
        axis.setTickMarkPaint(Color.GRAY);
    }
}
