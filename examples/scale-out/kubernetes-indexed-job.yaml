# A polyaudit fuzz campaign as a Kubernetes Indexed Job: 8 pods, each runs
# its shard (Kubernetes sets JOB_COMPLETION_INDEX; --shard auto/8 reads it)
# and writes its log and checkpoint to a shared volume. Rerun the Job after a
# failure and each shard resumes from its checkpoint. Merge afterwards with
#   polyaudit merge /results/shard-*.jsonl --out merged.jsonl --summary buckets.json
# The image is any Debian 12 image with polyaudit built (see the README).
apiVersion: batch/v1
kind: Job
metadata:
  name: polyaudit-fuzz
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: fuzz
          image: registry.example.com/polyaudit:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              polyaudit fuzz --shard auto/8 --seed 1 --seconds 3600 --resume
              --log /results/shard-$JOB_COMPLETION_INDEX.jsonl
              --checkpoint /results/shard-$JOB_COMPLETION_INDEX.checkpoint.json
              --report /results/shard-$JOB_COMPLETION_INDEX.report.json
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {memory: 4Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: polyaudit-results
