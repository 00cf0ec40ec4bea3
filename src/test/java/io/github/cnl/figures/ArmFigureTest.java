package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.PngAssert;
import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ArmFigureTest {

    @TempDir
    Path dir;

    /** A 3-joint arm of total length 30: joint positions for the given relative angles. */
    private static double[][] posture(double... angles) {
        double[] xs = new double[angles.length + 1];
        double[] ys = new double[angles.length + 1];
        double t = 0;
        for (int k = 0; k < angles.length; k++) {
            t += angles[k];
            xs[k + 1] = xs[k] + 10 * Math.cos(t);
            ys[k + 1] = ys[k] + 10 * Math.sin(t);
        }
        return new double[][] {xs, ys};
    }

    private static ArmFigure.Builder scene() {
        SeededRandom rng = new SeededRandom(11);
        List<double[]> points = new ArrayList<>();
        ArmFigure.Builder b = ArmFigure.builder(30);
        for (int i = 0; i < 200; i++) {
            double[][] p = posture(rng.nextDouble() * 2 * Math.PI, rng.nextGaussian(), rng.nextGaussian());
            double x = p[0][3];
            double y = p[1][3];
            points.add(new double[] {x, y});
            if (i % 5 == 0) {
                b.context(new double[] {x - 2, x + 3, y - 1, y + 2}, i / 5);
            }
        }
        double[][] reached = posture(0.3, 0.4, -0.2);
        return b.trainingEndPoints(points).goal(new double[] {reached[0][3] + 1, reached[1][3]}, reached[0], reached[1]);
    }

    @Test
    void write_fullScene_squarePictureWithTheGoalColour() throws IOException {
        Path png = dir.resolve("arm.png");
        assertEquals(png, scene().title("test arm").build().write(png));
        BufferedImage image = PngAssert.assertPicture(png, ArmFigure.DEFAULT_SIDE, ArmFigure.DEFAULT_SIDE, 50);
        int goalColour = ((Color) ChartStyle.color(0)).getRGB() & 0xFFFFFF;
        assertTrue(PngAssert.count(image, goalColour) > 50, "the goal and its posture are drawn");
    }

    @Test
    void write_onlyTheDisk_stillAPicture() throws IOException {
        Path png = dir.resolve("empty.png");
        ArmFigure.builder(50).size(300, 300).build().write(png);
        PngAssert.assertPicture(png, 300, 300, 5);
    }

    @Test
    void chart_wideOrTallPicture_equalUnitsPerPixelOnBothAxes() {
        for (int[] size : new int[][] {{1200, 600}, {500, 900}, {800, 800}}) {
            ArmFigure figure = scene().size(size[0], size[1]).build();
            double ratio = EqualAspect.unitsPerPixelRatio(figure.chart(), size[0], size[1]);
            assertEquals(1.0, ratio, 0.01, "x/y units per pixel at " + size[0] + "x" + size[1]);
        }
    }

    @Test
    void builder_badInputs_rejectedWithWhatIsAccepted() {
        assertEquals("reachRadius must be finite and > 0, got 0.0",
                assertThrows(IllegalArgumentException.class, () -> ArmFigure.builder(0)).getMessage());
        ArmFigure.Builder b = ArmFigure.builder(10);
        assertThrows(IllegalArgumentException.class, () -> b.context(new double[] {1, 0, 0, 1}, 3));
        assertThrows(IllegalArgumentException.class, () -> b.context(new double[] {0, 1, 0}, 3));
        assertThrows(IllegalArgumentException.class, () -> b.context(new double[] {0, 1, 0, Double.NaN}, 3));
        assertThrows(IllegalArgumentException.class, () -> b.contexts(List.of(new double[] {0, 1, 0, 1}), List.of()));
        assertThrows(IllegalArgumentException.class, () -> b.trainingEndPoints(List.of(new double[] {1})));
        assertThrows(IllegalArgumentException.class,
                () -> b.goal(new double[] {0, 0}, new double[] {0, 1}, new double[] {0}));
        assertThrows(IllegalArgumentException.class,
                () -> b.goal(new double[] {0, 0}, new double[] {0}, new double[] {0}));
        assertThrows(IllegalArgumentException.class, () -> b.size(100, 99));
    }

    @Test
    void builder_copiesArrays_laterChangesDoNotLeakIn() throws IOException {
        double[] xs = {0, 5, 10};
        double[] ys = {0, 0, 0};
        ArmFigure figure = ArmFigure.builder(10).goal(new double[] {10, 0}, xs, ys).build();
        xs[2] = Double.NaN;
        PngAssert.assertPicture(figure.write(dir.resolve("copy.png")), ArmFigure.DEFAULT_SIDE, ArmFigure.DEFAULT_SIDE, 5);
    }
}
