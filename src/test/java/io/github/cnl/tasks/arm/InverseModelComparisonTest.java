package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.cli.CompareCommand;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class InverseModelComparisonTest {

    /** What one model saw: the training set it was given and the goals it was asked. */
    private record Seen(TrainingSet training, List<Point2> goals) {
    }

    /** A nearest-neighbour method that records, per experience seed, what its models saw. */
    private static ComparisonMethod recording(String name, Map<Long, Seen> seen) {
        return new ComparisonMethod(name, (arm, seed) -> new InverseModel() {
            private final NearestNeighborInverseModel nn = new NearestNeighborInverseModel();
            private final List<Point2> goals = new ArrayList<>();

            @Override
            public String name() {
                return name;
            }

            @Override
            public void train(TrainingSet data) {
                nn.train(data);
                seen.put(seed, new Seen(data, goals));
            }

            @Override
            public double[] solve(Point2 goal) {
                goals.add(goal);
                return nn.solve(goal);
            }
        });
    }

    private static InverseModelComparison.Builder tiny() {
        return InverseModelComparison.builder().joints(List.of(2)).episodes(2).trainingSize(100).goals(20).seed(7);
    }

    @Test
    void everyMethod_seesTheSameTrainingSetAndGoalsForAnExperience() {
        Map<Long, Seen> a = new LinkedHashMap<>();
        Map<Long, Seen> b = new LinkedHashMap<>();
        InverseModelComparison comparison = InverseModelComparison.builder().joints(List.of(2, 3)).episodes(2)
                .trainingSize(50).goals(10).seed(3)
                .methods(List.of(recording("a", a), recording("b", b))).build();
        List<ComparisonResult> rows = comparison.run();
        assertEquals(8, rows.size());
        assertEquals(4, a.size());
        assertEquals(a.keySet(), b.keySet());
        for (int joints : List.of(2, 3)) {
            for (int episode = 0; episode < 2; episode++) {
                long seed = comparison.experienceSeed(joints, episode);
                assertEquals(SeededRandom.derive(3, joints, episode), seed);
                Seen seenA = a.get(seed);
                Seen seenB = b.get(seed);
                assertSame(seenA.training(), seenB.training());
                assertEquals(seenA.goals(), seenB.goals());
                ComparisonExperience expected = comparison.experience(joints, episode);
                assertEquals(expected.training(), seenA.training());
                assertEquals(expected.goals(), seenA.goals());
                assertEquals(joints, seenA.training().joints());
            }
        }
        // the same seed in another comparison gives the same data; another experience, other data
        InverseModelComparison again = InverseModelComparison.builder().joints(List.of(3)).episodes(1)
                .trainingSize(50).goals(10).seed(3).build();
        assertEquals(a.get(comparison.experienceSeed(3, 0)).training(), again.experience(3, 0).training());
        assertNotEquals(comparison.experience(3, 0).training(), comparison.experience(3, 1).training());
    }

    @Test
    void writeOutputs_tinyGrid_writesSortedCsvAndANonBlankChart(@TempDir Path dir) throws IOException {
        List<ComparisonResult> rows = tiny().build().writeOutputs(dir.resolve("out"), CompareCommand::writeChart);
        List<String> lines = Files.readAllLines(dir.resolve("out").resolve("compare.csv"));
        assertEquals("method,joints,episode,seed,mean_error,median_error,std_error,train_s,query_ms", lines.get(0));
        assertEquals(9, lines.size());
        List<String> methods = new ArrayList<>();
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",", -1);
            assertEquals(9, f.length, line);
            methods.add(f[0] + "/" + f[2]);
            assertEquals("2", f[1]);
            assertTrue(Double.parseDouble(f[7]) >= 0 && Double.parseDouble(f[8]) >= 0, line);
        }
        assertEquals(List.of("damped-least-squares/0", "damped-least-squares/1", "learner-kN-best/0",
                "learner-kN-best/1", "learner-kN0/0", "learner-kN0/1", "nearest-neighbour/0",
                "nearest-neighbour/1"), methods);
        for (ComparisonResult r : rows) {
            switch (r.method()) {
                case "damped-least-squares" -> assertTrue(r.meanError() <= 1e-9, r.toString());
                case "nearest-neighbour" -> assertTrue(r.meanError() > 0 && r.meanError() < 0.1, r.toString());
                default -> assertTrue(r.meanError() > 0 && r.meanError() < 0.5, r.toString());
            }
        }

        BufferedImage image = ImageIO.read(dir.resolve("out").resolve("compare.png").toFile());
        assertEquals(CompareCommand.CHART_WIDTH, image.getWidth());
        assertEquals(CompareCommand.CHART_HEIGHT, image.getHeight());
        Set<Integer> colours = new HashSet<>();
        for (int x = 0; x < image.getWidth(); x += 3) {
            for (int y = 0; y < image.getHeight(); y += 3) {
                colours.add(image.getRGB(x, y));
            }
        }
        assertTrue(colours.size() > 5, "distinct colours: " + colours.size());
    }

    @Test
    void sameSeed_sameCsvApartFromTheTimes_whateverTheThreads(@TempDir Path dir) throws IOException {
        ComparisonPlot none = (rows, file) -> { };
        tiny().build().writeOutputs(dir.resolve("one"), none);
        tiny().threads(2).build().writeOutputs(dir.resolve("two"), none);
        List<String> one = withoutTimes(Files.readAllLines(dir.resolve("one").resolve("compare.csv")));
        List<String> two = withoutTimes(Files.readAllLines(dir.resolve("two").resolve("compare.csv")));
        assertEquals(one, two);
        tiny().seed(8).build().writeOutputs(dir.resolve("other"), none);
        assertTrue(Files.notExists(dir.resolve("one").resolve("compare.png")));
        assertNotEquals(one, withoutTimes(Files.readAllLines(dir.resolve("other").resolve("compare.csv"))));
    }

    private static List<String> withoutTimes(List<String> lines) {
        List<String> kept = new ArrayList<>();
        for (String line : lines) {
            String[] f = line.split(",", -1);
            kept.add(String.join(",", Arrays.copyOf(f, f.length - 2)));
        }
        return kept;
    }

    @Test
    void standardMethods_useTheGivenBestNeighbourhoodOrEight() {
        List<ComparisonMethod> methods = InverseModelComparison.standardMethods(0.01, Map.of(2, 4.0));
        assertEquals(List.of("nearest-neighbour", "damped-least-squares", "learner-kN0", "learner-kN-best"),
                methods.stream().map(ComparisonMethod::name).toList());
        LearnerInverseModel zero = (LearnerInverseModel) methods.get(2).create(PlanarArm.equalSegments(2, 50), 1);
        LearnerInverseModel two = (LearnerInverseModel) methods.get(3).create(PlanarArm.equalSegments(2, 50), 1);
        LearnerInverseModel six = (LearnerInverseModel) methods.get(3).create(PlanarArm.equalSegments(6, 50), 1);
        assertEquals(0.0, zero.config().neighborhoodMultiplier());
        assertEquals(4.0, two.config().neighborhoodMultiplier());
        assertEquals(8.0, six.config().neighborhoodMultiplier());
        assertEquals(0.01, six.config().precisionRange());
        assertThrows(IllegalArgumentException.class, () -> InverseModelComparison.standardMethods(0.01, Map.of(2, -1.0)));
        assertThrows(IllegalArgumentException.class, () -> InverseModelComparison.standardMethods(1.5, Map.of()));
    }

    @Test
    void builder_badValues_throwNamingTheOption() {
        InverseModelComparison.Builder b = InverseModelComparison.builder();
        assertEquals("joints must be >= 2, got 1",
                assertThrows(IllegalArgumentException.class, () -> b.joints(List.of(2, 1))).getMessage());
        assertEquals("joints must not repeat, got 3 twice",
                assertThrows(IllegalArgumentException.class, () -> b.joints(List.of(3, 3))).getMessage());
        assertEquals("joints must list >= 1 arm, got none",
                assertThrows(IllegalArgumentException.class, () -> b.joints(List.of())).getMessage());
        assertEquals("episodes must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> b.episodes(0)).getMessage());
        assertEquals("train must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> b.trainingSize(0)).getMessage());
        assertEquals("exploit must be >= 1, got -3",
                assertThrows(IllegalArgumentException.class, () -> b.goals(-3)).getMessage());
        assertEquals("threads must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> b.threads(0)).getMessage());
        assertEquals("armLength must be finite and > 0, got 0.0",
                assertThrows(IllegalArgumentException.class, () -> b.armLength(0)).getMessage());
        assertEquals("methods must list >= 1 method, got none",
                assertThrows(IllegalArgumentException.class, () -> b.methods(List.of())).getMessage());
        assertEquals("method names must be distinct, got nearest-neighbour twice",
                assertThrows(IllegalArgumentException.class, () -> b.methods(
                        List.of(ComparisonMethod.nearestNeighbor(), ComparisonMethod.nearestNeighbor()))).getMessage());
        InverseModelComparison c = tiny().build();
        assertEquals("joints must be one of [2], got 3",
                assertThrows(IllegalArgumentException.class, () -> c.experience(3, 0)).getMessage());
        assertEquals("episode must be in [0, 2), got 2",
                assertThrows(IllegalArgumentException.class, () -> c.experience(2, 2)).getMessage());
    }
}
