# Trace one run as a Kubernetes Indexed Job: pod K of N traces shard K/N onto a shared volume
# (a ReadWriteMany claim); when the Job has completed, run the merge (the second Job below).
# A failed pod is restarted with the same index (backoffLimitPerIndex), which traces the same
# parts again: shards are independent and reproducible.
apiVersion: batch/v1
kind: Job
metadata:
  name: raymap-shards
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: trace
          image: raymap:latest
          resources:
            requests: { cpu: "16", memory: 16Gi }
          command: ["/bin/sh", "-c"]
          args:
            - >-
              rm -rf /data/run/shard-$JOB_COMPLETION_INDEX &&
              raymap trace /data/scene/lens.toml -o /data/run/shard-$JOB_COMPLETION_INDEX
              --shard $JOB_COMPLETION_INDEX/16 --threads 16
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: raymap-data }
---
apiVersion: batch/v1
kind: Job
metadata:
  name: raymap-merge
spec:
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: merge
          image: raymap:latest
          command: ["/bin/sh", "-c"]
          args:
            - raymap merge /data/run/shard-* -o /data/run/map
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: raymap-data }
