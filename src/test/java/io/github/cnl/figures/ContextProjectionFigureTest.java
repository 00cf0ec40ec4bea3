package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.experiment.PngAssert;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.jfree.chart.ChartRenderingInfo;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.ui.RectangleEdge;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ContextProjectionFigureTest {

    @TempDir
    Path dir;

    private static final LearnerStatistics NO_STATS = new LearnerStatistics(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);

    /** Two disjoint contexts in 3 perceptions: a weak one near the origin and a confident one further out. */
    private static LearnerSnapshot twoContexts() {
        return new LearnerSnapshot(List.of(
                new ContextSnapshot(0, new double[] {0, 0, 5}, new double[] {4, 4, 6}, 0, new double[] {1, 0, 0, 0}),
                new ContextSnapshot(1, new double[] {6, 6, 5}, new double[] {10, 10, 6}, 20, new double[] {2, 1, 1, 1})),
                NO_STATS);
    }

    @Test
    void write_anyTwoPerceptions_pictureWithLegend() throws IOException {
        Path png = dir.resolve("p02.png");
        ContextProjectionFigure.write(twoContexts(), 0, 2, png);
        PngAssert.assertPicture(png, ContextProjectionFigure.WIDTH, ContextProjectionFigure.HEIGHT, 30);
    }

    @Test
    void aSharedRange_setsTheColourScale_whateverTheContextsHold() {
        JFreeChart own = ContextProjectionFigure.chart(twoContexts(), 0, 1, "t", "x", "y");
        JFreeChart shared = ContextProjectionFigure.chart(twoContexts(), 0, 1, "t", "x", "y",
                new ConfidenceRange(-4, 30));
        assertEquals(List.of(0.0, 20.0), scaleBounds(own));
        assertEquals(List.of(-4.0, 30.0), scaleBounds(shared));
    }

    @Test
    void theRangeOfSeveralSnapshots_spansAllTheirContexts() {
        LearnerSnapshot low = new LearnerSnapshot(List.of(new ContextSnapshot(0, new double[] {0, 0},
                new double[] {1, 1}, -3, new double[] {1, 0, 0})), NO_STATS);
        assertEquals(new ConfidenceRange(-3, 20), ConfidenceRange.of(List.of(twoContexts(), low)));
        assertThrows(IllegalArgumentException.class, () -> new ConfidenceRange(2, 1));
    }

    private static List<Double> scaleBounds(JFreeChart chart) {
        for (int i = 0; i < chart.getSubtitleCount(); i++) {
            if (chart.getSubtitle(i) instanceof org.jfree.chart.title.PaintScaleLegend legend) {
                return List.of(legend.getScale().getLowerBound(), legend.getScale().getUpperBound());
            }
        }
        throw new AssertionError("no colour scale");
    }

    @Test
    void chart_moreConfidentContext_isDrawnDarker() {
        JFreeChart chart = ContextProjectionFigure.chart(twoContexts(), 0, 1, "t", "x", "y");
        int w = ContextProjectionFigure.WIDTH;
        int h = ContextProjectionFigure.HEIGHT;
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        ChartRenderingInfo info = new ChartRenderingInfo();
        Graphics2D g = image.createGraphics();
        chart.draw(g, new Rectangle2D.Double(0, 0, w, h), info);
        g.dispose();
        Rectangle2D area = info.getPlotInfo().getDataArea();
        XYPlot plot = chart.getXYPlot();
        int weak = image.getRGB(px(plot, area, 2), py(plot, area, 2));
        int strong = image.getRGB(px(plot, area, 8), py(plot, area, 8));
        assertTrue(luminance(strong) < luminance(weak) - 40,
                "confidence 20 is darker than confidence 0: " + luminance(strong) + " vs " + luminance(weak));
        assertTrue(luminance(weak) < 250, "even the weakest context is tinted");
    }

    private static int px(XYPlot plot, Rectangle2D area, double x) {
        return (int) plot.getDomainAxis().valueToJava2D(x, area, RectangleEdge.BOTTOM);
    }

    private static int py(XYPlot plot, Rectangle2D area, double y) {
        return (int) plot.getRangeAxis().valueToJava2D(y, area, RectangleEdge.LEFT);
    }

    private static double luminance(int rgb) {
        Color c = new Color(rgb);
        return 0.2126 * c.getRed() + 0.7152 * c.getGreen() + 0.0722 * c.getBlue();
    }

    @Test
    void write_perceptionOutOfRange_namesTheArgumentAndRange() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ContextProjectionFigure.write(twoContexts(), 3, 0, dir.resolve("x.png")));
        assertEquals("perceptionX must be in [0, 2] (the snapshot has 3 perceptions), got 3", e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> ContextProjectionFigure.write(twoContexts(), 0, -1, dir.resolve("x.png")));
        assertTrue(e.getMessage().startsWith("perceptionY must be in [0, 2]"), e.getMessage());
    }

    @Test
    void write_samePerceptionTwice_rejected() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ContextProjectionFigure.write(twoContexts(), 1, 1, dir.resolve("x.png")));
        assertEquals("perceptionY must differ from perceptionX, both are 1", e.getMessage());
    }

    @Test
    void write_noContext_rejected() {
        LearnerSnapshot empty = new LearnerSnapshot(List.of(), NO_STATS);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ContextProjectionFigure.write(empty, 0, 1, dir.resolve("x.png")));
        assertEquals("snapshot must hold at least one context, got none", e.getMessage());
    }

    @Test
    void write_singleContext_degenerateScaleStillDrawn() throws IOException {
        LearnerSnapshot one = new LearnerSnapshot(List.of(new ContextSnapshot(7, new double[] {1, 1},
                new double[] {1, 2}, 3, new double[] {0, 0, 0})), NO_STATS);
        Path png = dir.resolve("one.png");
        ContextProjectionFigure.write(one, 0, 1, png, "one context", "p0", "p1");
        PngAssert.assertPicture(png, ContextProjectionFigure.WIDTH, ContextProjectionFigure.HEIGHT, 10);
    }
}
