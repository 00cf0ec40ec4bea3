package io.github.cnl.experiment;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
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
 * Pictures of one learnt arm: runs one experience in detail and draws the exploration's end points
 * (the paper's Fig. 4), the contexts' (x, y) ranges and a few goals with the postures reached; the
 * contexts projected onto (x, y) coloured by confidence (the paper's Figs. 1-2); and the contexts as
 * a CSV table.
 */
final class ArmPictures {

    /** How many goals, with their reached postures, the arm picture shows. */
    public static final int GOALS_SHOWN = 12;

    private ArmPictures() {
    }

    /**
     * @param parameters the experience to run and draw
     * @param dir the directory to write into (created if needed)
     * @param prefix the files' name prefix
     * @return the files written: {@code prefix-arm.png}, {@code prefix-contexts-xy.png},
     *     {@code prefix-contexts.csv}
     * @throws IOException if a file cannot be written
     */
    public static List<Path> write(ExperienceParameters parameters, Path dir, String prefix) throws IOException {
        Objects.requireNonNull(parameters, "parameters");
        Files.createDirectories(dir);
        ExperienceRun run = LearningExperience.runDetailed(parameters);
        PlanarArm arm = run.arm();
        LearnerSnapshot snapshot = run.learner().snapshot();
        String subtitle = String.format(Locale.ROOT,
                "%d joints, ρ = %s, k_N = %s, %d postures; mean goal error %.2f %% of the reach diameter 2L",
                arm.joints(), parameters.precisionRange(), parameters.neighborhoodMultiplier(),
                parameters.trainingCycles(), 100 * run.result().meanError());

        ArmFigure.Builder figure = ArmFigure.builder(arm.reachableZone().outerRadius())
                .title("A learnt arm: exploration, contexts on (x, y) and goals reached")
                .subtitle(subtitle);
        List<double[]> ends = new ArrayList<>();
        for (Point2 p : run.trainingEndPoints()) {
            ends.add(new double[] {p.x(), p.y()});
        }
        figure.trainingEndPoints(ends);
        for (ContextSnapshot c : snapshot.contexts()) {
            figure.context(new double[] {c.start(0), c.end(0), c.start(1), c.end(1)}, c.confidence());
        }
        double[] xs = new double[arm.joints() + 1];
        double[] ys = new double[arm.joints() + 1];
        for (int g = 0; g < Math.min(GOALS_SHOWN, run.goals().size()); g++) {
            arm.jointPositions(run.reachedPostures().get(g), xs, ys);
            Point2 goal = run.goals().get(g);
            figure.goal(new double[] {goal.x(), goal.y()}, xs.clone(), ys.clone());
        }
        List<Path> written = new ArrayList<>();
        written.add(figure.build().write(dir.resolve(prefix + "-arm.png")));
        written.add(ContextProjectionFigure.write(snapshot, 0, 1, dir.resolve(prefix + "-contexts-xy.png"),
                "Contexts projected onto (x, y), by confidence", "x (length units)", "y (length units)"));
        written.add(SnapshotCsv.write(snapshot, dir.resolve(prefix + "-contexts.csv")));
        return written;
    }
}
