package io.github.cnl.studies;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.figures.ArmFigure;
import io.github.cnl.figures.ConfidenceRange;
import io.github.cnl.figures.ContextProjectionFigure;
import io.github.cnl.figures.SnapshotCsv;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * Pictures of one learnt arm: runs one episode in detail and draws the exploration's end points
 * (the paper's Fig. 4), the contexts' (x, y) ranges and a few goals with the postures reached; the
 * contexts projected onto (x, y) coloured by confidence (the paper's Figs. 1-2); and the contexts as
 * a CSV table.
 */
public final class ArmPictures {

    /** How many goals, with their reached postures, the arm picture shows. */
    public static final int GOALS_SHOWN = 12;

    private ArmPictures() {
    }

    /**
     * {@return its learner's perceptions with their units: {@code x_lu}, {@code y_lu} (the arm's
     *     length unit), {@code theta1_crad} ... {@code theta(n-1)_crad} (centiradians)}
     *
     * @param joints the planar arm's joints n
     */
    public static List<String> perceptionNames(int joints) {
        List<String> names = new ArrayList<>(List.of("x_lu", "y_lu"));
        for (int k = 1; k < joints; k++) {
            names.add("theta" + k + "_crad");
        }
        return names;
    }

    /**
     * {@return the files written: {@code prefix-arm.png}, {@code prefix-contexts-xy.png},
     *     {@code prefix-contexts.csv}}
     *
     * @param parameters the episode to run and draw
     * @param dir the directory to write into (created if needed)
     * @param prefix the files' name prefix
     * @throws IOException if a file cannot be written
     */
    public static List<Path> write(EpisodeParameters parameters, Path dir, String prefix) throws IOException {
        return write(picture(parameters), dir, prefix);
    }

    /**
     * Runs one episode in detail for its picture.
     *
     * @param parameters the episode to run
     * @return what its picture shows
     */
    public static Picture picture(EpisodeParameters parameters) {
        Objects.requireNonNull(parameters, "parameters");
        EpisodeRun run = LearningEpisode.runDetailed(parameters);
        return new Picture(run.arm(), run.learner().snapshot(), run.trainingEndPoints(), run.goals(),
                run.reachedPostures(), subtitle(run.arm().joints(), parameters.precisionRange(),
                        parameters.neighborhoodMultiplier(), parameters.trainingCycles(), run.outcome().meanError()));
    }

    /**
     * Draws several pictures, every colour scale of confidence spanning the confidences of all their
     * contexts, so that their colours compare (the paper's Fig. 4 without and with cooperation).
     *
     * @param pictures what to draw, at least one
     * @param dir the directory to write into (created if needed)
     * @param prefixes the files' name prefix of each picture, as many as pictures
     * @return the files written, three per picture in order (see {@link #write(Picture, Path, String)})
     * @throws IllegalArgumentException if there are no pictures or not one prefix each
     * @throws IOException if a file cannot be written
     */
    public static List<Path> write(List<Picture> pictures, Path dir, List<String> prefixes) throws IOException {
        if (pictures.isEmpty() || pictures.size() != prefixes.size()) {
            throw new IllegalArgumentException("one prefix per picture and at least one picture, got "
                    + pictures.size() + " pictures and " + prefixes.size() + " prefixes");
        }
        List<LearnerSnapshot> snapshots = pictures.stream().map(Picture::contexts).toList();
        ConfidenceRange range = snapshots.stream().allMatch(s -> s.contexts().isEmpty()) ? null
                : ConfidenceRange.of(snapshots);
        List<Path> written = new ArrayList<>();
        for (int i = 0; i < pictures.size(); i++) {
            written.addAll(write(pictures.get(i), range, dir, prefixes.get(i)));
        }
        return written;
    }

    /**
     * The subtitle of a picture.
     *
     * @param joints the arm's joints
     * @param precision ρ
     * @param neighborhood k_N
     * @param postures the learning situations
     * @param meanError the episode's mean goal error, a fraction of the reach diameter
     * @return e.g. {@code 3 joints, ρ = 0.03, k_N = 8.0, 1000 postures; mean goal error 1.23 % of the reach diameter 2L}
     */
    public static String subtitle(int joints, double precision, double neighborhood, int postures, double meanError) {
        return String.format(Locale.ROOT,
                "%d joints, ρ = %s, k_N = %s, %d postures; mean goal error %.2f %% of the reach diameter 2L",
                joints, precision, neighborhood, postures, 100 * meanError);
    }

    /**
     * What a picture of one learnt arm shows.
     *
     * @param arm the arm
     * @param contexts the snapshot of the learner whose contexts are drawn (perceptions x, y first)
     * @param trainingEndPoints the end points of the training postures
     * @param goals the goals, in exploitation order
     * @param postures the posture answered for each goal, in radians
     * @param subtitle the picture's subtitle
     */
    public record Picture(PlanarArm arm, LearnerSnapshot contexts, List<Point2> trainingEndPoints, List<Point2> goals,
            List<double[]> postures, String subtitle) {

        /**
         * Requires every part.
         *
         * @param arm the arm
         * @param contexts the snapshot of the learner whose contexts are drawn
         * @param trainingEndPoints the end points of the training postures
         * @param goals the goals
         * @param postures the posture answered for each goal
         * @param subtitle the picture's subtitle
         */
        public Picture {
            Objects.requireNonNull(arm, "arm");
            Objects.requireNonNull(contexts, "contexts");
            Objects.requireNonNull(subtitle, "subtitle");
            trainingEndPoints = List.copyOf(trainingEndPoints);
            goals = List.copyOf(goals);
            postures = List.copyOf(postures);
        }
    }

    /**
     * {@return the files written: {@code prefix-arm.png}, {@code prefix-contexts-xy.png},
     *     {@code prefix-contexts.csv}}
     *
     * @param picture what to draw
     * @param dir the directory to write into (created if needed)
     * @param prefix the files' name prefix
     * @throws IOException if a file cannot be written
     */
    public static List<Path> write(Picture picture, Path dir, String prefix) throws IOException {
        return write(picture, null, dir, prefix);
    }

    private static List<Path> write(Picture picture, ConfidenceRange range, Path dir, String prefix)
            throws IOException {
        Objects.requireNonNull(picture, "picture");
        Files.createDirectories(dir);
        PlanarArm arm = picture.arm();
        LearnerSnapshot snapshot = picture.contexts();
        ArmFigure.Builder figure = ArmFigure.builder(arm.reachableZone().outerRadius())
                .title("A learnt arm: exploration, contexts on (x, y) and goals reached")
                .subtitle(picture.subtitle());
        if (range != null) {
            figure.confidenceRange(range);
        }
        List<double[]> ends = new ArrayList<>();
        for (Point2 p : picture.trainingEndPoints()) {
            ends.add(new double[] {p.x(), p.y()});
        }
        figure.trainingEndPoints(ends);
        for (ContextSnapshot c : snapshot.contexts()) {
            figure.context(new double[] {c.start(0), c.end(0), c.start(1), c.end(1)}, c.confidence());
        }
        double[] xs = new double[arm.joints() + 1];
        double[] ys = new double[arm.joints() + 1];
        for (int g = 0; g < Math.min(GOALS_SHOWN, picture.goals().size()); g++) {
            arm.jointPositions(picture.postures().get(g), xs, ys);
            Point2 goal = picture.goals().get(g);
            figure.goal(new double[] {goal.x(), goal.y()}, xs.clone(), ys.clone());
        }
        List<Path> written = new ArrayList<>();
        written.add(figure.build().write(dir.resolve(prefix + "-arm.png")));
        written.add(ContextProjectionFigure.write(snapshot, 0, 1, dir.resolve(prefix + "-contexts-xy.png"),
                "Contexts projected onto (x, y), by confidence", "x (length units)", "y (length units)", range));
        written.add(SnapshotCsv.write(snapshot, dir.resolve(prefix + "-contexts.csv"), perceptionNames(arm.joints())));
        return written;
    }
}
