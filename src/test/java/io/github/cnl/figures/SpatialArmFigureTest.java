package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.PngAssert;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.EpisodeTrace;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.SpatialArm;
import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SpatialArmFigureTest {

    @TempDir
    Path dir;

    private static final int WIDTH = 3 * SpatialArmFigure.DEFAULT_PANEL;
    private static final int HEIGHT = SpatialArmFigure.DEFAULT_PANEL + 78 + 44;

    @Test
    void write_threeProjections_eachWithThePosturesColour() throws IOException {
        SpatialArm arm = SpatialArm.of(5);
        SeededRandom rng = new SeededRandom(3);
        SpatialArmFigure.Builder b = SpatialArmFigure.builder(50).title("test arm").subtitle("synthetic");
        List<double[]> ends = new ArrayList<>();
        for (int i = 0; i < 300; i++) {
            double[] posture = new double[5];
            for (int k = 0; k < 5; k++) {
                posture[k] = rng.nextGaussian();
            }
            double[] end = arm.position(posture);
            ends.add(end);
            if (i < 40) {
                b.goal(new double[] {end[0] + 2, end[1] - 1, end[2] + 1}, end);
            }
            if (i < 3) {
                b.posture(new double[] {end[0] + 2, end[1] - 1, end[2] + 1}, arm.jointPositions(posture));
            }
        }
        Path png = dir.resolve("spatial.png");
        assertEquals(png, b.trainingEndPoints(ends).build().write(png));
        BufferedImage image = PngAssert.assertPicture(png, WIDTH, HEIGHT, 50);
        int ink = ((Color) ChartStyle.color(0)).getRGB() & 0xFFFFFF;
        for (int v = 0; v < 3; v++) {
            long count = 0;
            for (int y = 0; y < HEIGHT; y++) {
                for (int x = v * WIDTH / 3; x < (v + 1) * WIDTH / 3; x++) {
                    if ((image.getRGB(x, y) & 0xFFFFFF) == ink) {
                        count++;
                    }
                }
            }
            assertTrue(count > 30, "panel " + v + " draws the first posture: " + count + " pixels");
        }
    }

    @Test
    void of_drawsAnEpisodeOfTheSpatialTask() throws IOException {
        ArmTask task = ArmTask.spatial(4);
        LearnerConfig config = LearnerConfig.builder().perceptions(task.perceptions()).build();
        EpisodeTrace trace = new Episode(config, task,
                Protocol.builder().learningCycles(200).exploitationCycles(30).build(), 2).trace();
        Path png = dir.resolve("episode.png");
        SpatialArmFigure.of(task, trace, 4, "k_N = 0").build().write(png);
        PngAssert.assertPicture(png, WIDTH, HEIGHT, 50);
    }

    @Test
    void badInput_isRefused() {
        ArmTask planar = ArmTask.planar(3);
        LearnerConfig config = LearnerConfig.builder().perceptions(planar.perceptions()).build();
        EpisodeTrace trace = new Episode(config, planar,
                Protocol.builder().learningCycles(20).exploitationCycles(2).build(), 1).trace();
        assertTrue(assertThrows(IllegalArgumentException.class, () -> SpatialArmFigure.of(planar, trace, 2, ""))
                .getMessage().startsWith("task must be a spatial arm task"));
        SpatialArmFigure.Builder b = SpatialArmFigure.builder(50);
        assertThrows(IllegalArgumentException.class, () -> SpatialArmFigure.builder(0));
        assertThrows(IllegalArgumentException.class, () -> b.goal(new double[] {1, 2}, new double[3]));
        assertThrows(IllegalArgumentException.class, () -> b.posture(new double[3], new double[][] {{0, 0, 0}}));
        assertThrows(IllegalArgumentException.class, () -> b.outline(List.of(new double[] {-1, 0})));
        assertThrows(IllegalArgumentException.class, () -> b.panelSize(100));
        assertThrows(IllegalArgumentException.class,
                () -> b.trainingEndPoints(List.of(new double[] {0, Double.NaN, 0})));
    }
}
