package io.github.cnl.experiment;

/** Thrown when one experience of a run fails; names the experience and carries the cause. */
final class ExperienceFailure extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /**
     * @param planned the experience that failed
     * @param cause why
     */
    public ExperienceFailure(PlannedExperience planned, Throwable cause) {
        super("experience " + planned.key() + " (seed " + planned.seed() + ") failed: " + cause, cause);
    }
}
